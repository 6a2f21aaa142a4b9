/* ssaobench method
{
  "name": "hemi-march-backface",
  "order": 131,
  "citation": "hemi-cosine's kernel (ssao-variants.md section 7) with each direction ray-marched in the depth buffer under a thickness model (as the visibility bitmask, Therrien, Levesque and Gilet 2023, arXiv 2301.11376, models the depth buffer); the back-face layer as in a back-face depth pass",
  "estimates": "A_cos = (1/pi) int V_R cos as hemi-march, with each texel solid down to the nearest back face behind it (the backface oracle's model) instead of a slab of T",
  "reference_channel": "AO",
  "samples": "D directions x K steps of hemi-march at N/2: each step reads its depth texel and the back-face layer's (2 fetches; and its normal)",
  "layout": "hemi-march-two-reads",
  "min_samples": 2,
  "tags": [
    "layers",
    "thickness"
  ],
  "compare_with": [
    "hemi-march"
  ],
  "oracle": "backface",
  "layers": [
    "backface"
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
      "help": "thickness T of a texel with no back face behind it (open geometry), in units of R; elsewhere the back-face layer gives it"
    }
  ]
}
*/
// hemi-march-backface: hemi-march whose steps take their texel's true
// thickness from the back-face depth layer (drawn for this method, timed as
// the pass "layers"): a step is blocked between beta R and that back face;
// T (thickness) serves where no back face lies behind. Each step reads two
// texels, so N buys half of hemi-march's steps.
#define MARCH_SLAB(texel, z) backface_slab(vec2(texel) + 0.5, z, P_thickness * u_radius)
#include "hemi_family.glsl"

#include "hemi_march_body.glsl"
