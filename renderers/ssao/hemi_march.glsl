/* ssaobench method
{
  "name": "hemi-march",
  "order": 130,
  "citation": "hemi-cosine's kernel (ssao-variants.md section 7) with each direction ray-marched in the depth buffer under a thickness model (as the visibility bitmask, Therrien, Levesque and Gilet 2023, arXiv 2301.11376, models the depth buffer)",
  "estimates": "cosine-weighted AO under a constant-thickness depth buffer (its limit: oracle-thick-T)",
  "reference_channel": "AO",
  "samples": "N / K cosine-distributed directions x K = steps march steps",
  "layout": "hemi-march",
  "min_samples": 1,
  "tags": [
    "thickness"
  ],
  "compare_with": [
    "hemi-cosine"
  ],
  "oracle": "thick",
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
      "help": "thickness T of every depth texel, in units of R, measured along the view ray as the thick oracle does"
    }
  ]
}
*/
// hemi-march: the hemisphere kernel of hemi-cosine (cosine-distributed
// directions, i.i.d. per seed; the tile shifts xi1 and turns the frame per
// pixel) with each direction marched in K = steps steps up to R instead of
// testing its end point alone (march_visibility in hemi_family.glsl: blocked
// where a step lies between 0.05 R and T R behind the depth buffer).
// Estimates A_cos = (1/pi) int V_R cos under the thickness model: its limit
// approaches the thick oracle at the same T. N = D directions x K steps.
#include "hemi_family.glsl"

#include "hemi_march_body.glsl"
