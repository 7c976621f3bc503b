// The course page's own script: size the iframe to the height the widget reports. A classic
// script in <head>, so the listener is there before the frame exists: a self-contained frame can
// post its first height before a deferred or module script of the page has run, and that message
// would be lost (the frame only posts again when its height changes).
window.addEventListener('message', (event) => {
  const frame = document.getElementById('demo-frame');
  if (!frame || event.source !== frame.contentWindow) return;
  const data = event.data;
  if (data && data.type === 'knotshift:resize' && Number.isFinite(data.height)) {
    frame.style.height = `${Math.ceil(data.height) + 2}px`;
  }
});
