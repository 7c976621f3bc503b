// The docs pages' own script (classic, in <head>, so the listener is there before a frame posts
// its first height): each iframe of embed.html takes the height it reports.
window.addEventListener('message', (event) => {
  const data = event.data;
  if (data?.type !== 'knotshift:resize' || !Number.isFinite(data.height)) return;
  for (const frame of document.querySelectorAll('iframe')) {
    if (frame.contentWindow === event.source)
      frame.style.height = `${Math.ceil(data.height) + 2}px`;
  }
});
