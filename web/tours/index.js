// The tours shipped with the playground: every web/tours/*.json, each a chunk of its own that is
// loaded when its tour is opened (and precached for offline use like every script). Vite
// replaces the call at build time, so only the pages import this file (lib/tour-player.js);
// lib/tour.js itself runs in node too.
export const SHIPPED_TOURS = import.meta.glob('./*.json', { import: 'default' });
