/* ssaobench method
{
  "name": "vbao-backface",
  "order": 121,
  "citation": "Therrien, Levesque, Gilet 2023, Screen Space Indirect Lighting with Visibility Bitmask (arXiv 2301.11376), for AO on gtao's slices; the back-face layer as in a back-face depth pass (a texel's thickness down to the nearest back face behind it)",
  "estimates": "as vbao (weight=uniform: the visible fraction of each slice's angle; weight=cos: cosine-weighted AO), with each texel solid down to the nearest back face behind it (the backface oracle's model) instead of a slab of T",
  "reference_channel": "",
  "samples": "S slices x 2 sides x K steps, K and S of gtao at N/2: each step reads its depth texel and the back-face layer's (2 fetches)",
  "layout": "gtao-two-reads",
  "min_samples": 4,
  "tags": [
    "thickness",
    "layers"
  ],
  "compare_with": [
    "vbao"
  ],
  "oracle": "backface",
  "layers": [
    "backface"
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
      "help": "thickness T of a texel with no back face behind it (open geometry), in units of R; elsewhere the back-face layer gives it"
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
// vbao-backface: vbao whose samples take their texel's true thickness from
// the back-face depth layer (the nearest back face behind each texel's first
// hit, drawn for this method and timed as the pass "layers"): the slab of a
// sample runs down to that back face, so a thin closed object lets light
// pass behind it and a thick one does not, with no guessed T; T (thickness)
// serves where no back face lies behind (a single-sided wall, a floor). Each
// step reads two texels, so N buys half of vbao's steps.
#define BITMASK_SLAB(window, q) backface_slab(window, -(q).z, P_thickness * u_radius)
#include "bitmask_family.glsl"
