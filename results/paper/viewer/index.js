window.SSAO_VIEWS = [
 {
  "id": "buddha-front-three-quarter",
  "title": "buddha, view front-three-quarter",
  "file": "viewer/buddha-front-three-quarter.js"
 },
 {
  "id": "buddha-upper-body",
  "title": "buddha, view upper-body",
  "file": "viewer/buddha-upper-body.js"
 },
 {
  "id": "bunny-front-three-quarter",
  "title": "bunny, view front-three-quarter",
  "file": "viewer/bunny-front-three-quarter.js"
 },
 {
  "id": "cornell-box-front",
  "title": "cornell-box, view front",
  "file": "viewer/cornell-box-front.js"
 },
 {
  "id": "dragon-front-three-quarter",
  "title": "dragon, view front-three-quarter",
  "file": "viewer/dragon-front-three-quarter.js"
 },
 {
  "id": "living-room-ao-camera",
  "title": "living-room, view ao-camera",
  "file": "viewer/living-room-ao-camera.js"
 },
 {
  "id": "living-room-camera",
  "title": "living-room, view camera",
  "file": "viewer/living-room-camera.js"
 },
 {
  "id": "lost-empire-cavern-up",
  "title": "lost-empire, view cavern-up",
  "file": "viewer/lost-empire-cavern-up.js"
 },
 {
  "id": "lost-empire-plaza-down",
  "title": "lost-empire, view plaza-down",
  "file": "viewer/lost-empire-plaza-down.js"
 },
 {
  "id": "lost-empire-street",
  "title": "lost-empire, view street",
  "file": "viewer/lost-empire-street.js"
 },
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
  "id": "mori-knob-from-above",
  "title": "mori-knob, view from-above",
  "file": "viewer/mori-knob-from-above.js"
 },
 {
  "id": "mori-knob-front",
  "title": "mori-knob, view front",
  "file": "viewer/mori-knob-front.js"
 },
 {
  "id": "mori-knob-low",
  "title": "mori-knob, view low",
  "file": "viewer/mori-knob-low.js"
 },
 {
  "id": "plane-0",
  "title": "plane, view 0",
  "file": "viewer/plane-0.js"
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
  "id": "sibenik-altar-to-entrance",
  "title": "sibenik, view altar-to-entrance",
  "file": "viewer/sibenik-altar-to-entrance.js"
 },
 {
  "id": "sibenik-nave",
  "title": "sibenik, view nave",
  "file": "viewer/sibenik-nave.js"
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
