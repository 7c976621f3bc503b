// The course page's own script: size the iframe to the height the widget reports.
const frame = document.getElementById('demo-frame');
window.addEventListener('message', (event) => {
  if (event.source !== frame.contentWindow) return;
  const data = event.data;
  if (data && data.type === 'knotshift:resize' && Number.isFinite(data.height)) {
    frame.style.height = `${Math.ceil(data.height) + 2}px`;
  }
});
