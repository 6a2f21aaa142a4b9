/* ssaobench method
{
  "name": "vbao",
  "order": 120,
  "citation": "Therrien, Levesque, Gilet 2023, Screen Space Indirect Lighting with Visibility Bitmask (arXiv 2301.11376), for AO on gtao's slices",
  "estimates": "weight=uniform (the source's): the visible fraction of each slice's angle (32 equal sectors), neither uniform nor cosine-weighted AO; weight=cos: cosine-weighted AO under a constant-thickness depth buffer",
  "reference_channel": "",
  "samples": "S slices x 2 sides x K steps, K = 2^floor(log2 sqrt(N/2)), S = N / 2K (as gtao)",
  "layout": "gtao",
  "min_samples": 2,
  "tags": [
    "thickness"
  ],
  "compare_with": [
    "gtao"
  ],
  "oracle": "thick",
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
      "help": "thickness T of every depth texel, in units of R, along the view ray in depth (the thick oracle's slab); chosen as the marched methods' on the built-in scenes"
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
// vbao: Therrien, Levesque and Gilet 2023, "Screen Space Indirect Lighting
// with Visibility Bitmask" (arXiv 2301.11376), for AO: gtao's slices and
// horizon search (phi_k = pi (k + u)/S, K steps a side at ((j + u_j)/K +
// s_min) r', r' = R S / z), but each slice keeps a bitmask of 32 sectors of
// equal angle over the half-circle about the projected normal instead of two
// horizons. A sample Q within R of p occludes the sectors between the angles
// (from the view vector) of Q and of Q pushed back along its view ray to
// depth + T R (parameter thickness, in units of R: the thick oracle's slab),
// so light passes behind surfaces of constant thickness.
//   weight=uniform (the source's): A = 1 - (occluded sectors) / 32 per slice,
//     averaged: a visible fraction of each slice's angle, neither uniform
//     (solid-angle) nor cosine-weighted AO;
//   weight=cos: each free sector weighted by |n_p| int cos(theta - gamma)
//     |sin theta| over it (gtao's inner integral), which estimates
//     cosine-weighted AO under the thickness model.
// N = S slices x 2 sides x K steps, as gtao.
#define BITMASK_SLAB(window, q) (P_thickness * u_radius)
#include "bitmask_family.glsl"
