window.SSAO_VIEWS = [
 {
  "id": "lucy-front-three-quarter",
  "title": "lucy, view front-three-quarter",
  "file": "viewer/lucy-front-three-quarter.js"
 },
 {
  "id": "lucy-upper-body",
  "title": "lucy, view upper-body",
  "file": "viewer/lucy-upper-body.js"
 },
 {
  "id": "scrub-pine-from-above",
  "title": "scrub-pine, view from-above",
  "file": "viewer/scrub-pine-from-above.js"
 },
 {
  "id": "scrub-pine-level",
  "title": "scrub-pine, view level",
  "file": "viewer/scrub-pine-level.js"
 },
 {
  "id": "scrub-pine-under-canopy",
  "title": "scrub-pine, view under-canopy",
  "file": "viewer/scrub-pine-under-canopy.js"
 },
 {
  "id": "sponza-dabrovic-arcade",
  "title": "sponza-dabrovic, view arcade",
  "file": "viewer/sponza-dabrovic-arcade.js"
 },
 {
  "id": "sponza-dabrovic-atrium",
  "title": "sponza-dabrovic, view atrium",
  "file": "viewer/sponza-dabrovic-atrium.js"
 },
 {
  "id": "sports-car-from-above",
  "title": "sports-car, view from-above",
  "file": "viewer/sports-car-from-above.js"
 },
 {
  "id": "sports-car-side",
  "title": "sports-car, view side",
  "file": "viewer/sports-car-side.js"
 },
 {
  "id": "sports-car-three-quarter",
  "title": "sports-car, view three-quarter",
  "file": "viewer/sports-car-three-quarter.js"
 }
];
