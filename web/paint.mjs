// When the first paint has been shown. Work that is not needed to show the
// numbers (the 3D view, the explanation, the operations, copy as code) waits
// for it: started earlier, it competed on the main thread and the raster and
// display threads with the frame it came after, which then reached the screen
// later (about 50 ms of script between the paint and its presentation here).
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

/**
 * When the main thread has produced the first frame (its style, layout and
 * paint are done; raster and presentation go on in other threads).
 */
export function afterFirstFrame() {
  return new Promise((resolve) => {
    let done = false;
    const finish = () => {
      if (done) return;
      done = true;
      setTimeout(resolve, 0);
    };
    setTimeout(finish, FALLBACK_MS); // no frames: a tab opened in the background
    requestAnimationFrame(finish);
  });
}
