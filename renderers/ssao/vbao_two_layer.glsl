/* ssaobench method
{
  "name": "vbao-two-layer",
  "order": 122,
  "citation": "Therrien, Levesque, Gilet 2023, Screen Space Indirect Lighting with Visibility Bitmask (arXiv 2301.11376), for AO on gtao's slices; the second layer of a deep G-buffer (Mara, McGuire, Nowrouzezahrai and Luebke 2016, two-pass, minimum separation 0.25 R)",
  "estimates": "as vbao (weight=uniform: the visible fraction of each slice's angle; weight=cos: cosine-weighted AO), each step testing the depth buffer's texel and the second layer's, each a slab of T (the two-layer oracle's model)",
  "reference_channel": "",
  "samples": "S slices x 2 sides x K steps, K and S of gtao at N/2: each step reads its depth texel and the second layer's (2 fetches)",
  "layout": "gtao-two-reads",
  "min_samples": 4,
  "tags": [
    "thickness",
    "layers"
  ],
  "compare_with": [
    "vbao"
  ],
  "oracle": "two-layer",
  "layers": [
    "second"
  ],
  "orientation": {
    "unoccluded": 1.0,
    "below": 0.09,
    "above": 0.02,
    "band_below": 0.05,
    "band_above": 0.05,
    "why": "exact on a plane but where a clamped fetch beyond a receding edge reads a nearer texel, whose slab then covers sectors (worst -0.084, up-wall's top strip)"
  },
  "params": [
    {
      "name": "thickness",
      "default": "1",
      "range": [
        0.0,
        1e+30
      ],
      "tune": [
        0.05,
        4.0
      ],
      "log": true,
      "help": "thickness T of every texel of both layers, in units of R, along the view ray in depth"
    },
    {
      "name": "weight",
      "default": "uniform",
      "choices": [
        "uniform",
        "cos"
      ],
      "help": "sectors of equal weight (the source) or weighted by their projected cosine"
    }
  ]
}
*/
// vbao-two-layer: vbao over a deep G-buffer of two layers (the second: the
// first front face at least 0.25 R behind each texel's first hit, drawn for
// this method and timed as the pass "layers"): each step's texel occludes
// with the first layer's slab of T and with the second layer's, so that a
// surface hidden right behind the first (a box under a table) still
// shadows. Each step reads two texels, so N buys half of vbao's steps.
#define BITMASK_SLAB(window, q) (P_thickness * u_radius)
#define BITMASK_SECOND_LAYER
#include "bitmask_family.glsl"
