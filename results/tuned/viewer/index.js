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
 }
];
