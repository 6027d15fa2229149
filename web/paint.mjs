// When the first paint has been shown. The built page's script, and work
// that is not needed to show the numbers (the 3D view, the explanation, the
// operations, copy as code), wait for it: started earlier, they competed on
// the main thread and the raster and display threads with the frame they came
// after, which then reached the screen later (50-70 ms of script between the
// paint and its presentation in traces here).
const FALLBACK_MS = 1000; // no paint timing, or a tab opened in the background

export function afterFirstPaint() {
  return new Promise((resolve) => {
    let observer = null;
    let timer = 0;
    const finish = () => {
      observer?.disconnect();
      clearTimeout(timer);
      setTimeout(resolve, 0);
    };
    timer = setTimeout(finish, FALLBACK_MS);
    try {
      observer = new PerformanceObserver((list) => {
        if (list.getEntriesByName('first-contentful-paint').length) finish();
      });
      observer.observe({ type: 'paint', buffered: true });
    } catch {
      // No paint timing in this browser: the timer alone.
    }
  });
}
