/* ssaobench method
{
  "name": "hemi-march-two-layer",
  "order": 132,
  "citation": "hemi-cosine's kernel (ssao-variants.md section 7) with each direction ray-marched in the depth buffer under a thickness model (as the visibility bitmask, Therrien, Levesque and Gilet 2023, arXiv 2301.11376, models the depth buffer); the second layer of a deep G-buffer (Mara, McGuire, Nowrouzezahrai and Luebke 2016, two-pass, minimum separation 0.25 R)",
  "estimates": "A_cos = (1/pi) int V_R cos as hemi-march, each step tested against the depth buffer's slab of T and the second layer's (the two-layer oracle's model, the second layer a depth facing the camera)",
  "reference_channel": "AO",
  "samples": "D directions x K steps of hemi-march at N/2: each step reads its depth texel and the second layer's (2 fetches; and its normal)",
  "layout": "hemi-march-two-reads",
  "min_samples": 2,
  "tags": [
    "layers",
    "thickness"
  ],
  "compare_with": [
    "hemi-march"
  ],
  "oracle": "two-layer",
  "layers": [
    "second"
  ],
  "orientation": {
    "unoccluded": 1.0,
    "below": 0.07,
    "above": 0.02,
    "band_below": 0.05,
    "band_above": 0.09,
    "why": "hemisphere directions marched in 2 steps (the default), which pass between parts of the wall near the crease and lift the band (worst +0.067)"
  },
  "params": [
    {
      "name": "steps",
      "default": "2",
      "help": "march steps per direction up to R (N = directions x steps)"
    },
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
    }
  ]
}
*/
// hemi-march-two-layer: hemi-march over a deep G-buffer of two layers (the
// second: the first front face at least 0.25 R behind each texel's first
// hit, drawn for this method, timed as the pass "layers"): a step is also
// blocked between beta R and T R behind the second layer's depth. Each step
// reads two texels, so N buys half of hemi-march's steps.
#define MARCH_SECOND_LAYER
#include "hemi_family.glsl"

#include "hemi_march_body.glsl"
