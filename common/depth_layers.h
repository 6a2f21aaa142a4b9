// What the two-layer oracle (reference/oracles/two_layer.cpp) and the
// renderer's second depth layer share: the second layer is the first
// front-facing surface at least this far behind a texel's first hit, in
// units of R (the minimum separation of Mara, McGuire, Nowrouzezahrai and
// Luebke 2016's deep G-buffer). And the gap a back-face layer keeps behind
// the first hit, so that a surface seen from behind is not its own back face.
#pragma once

namespace ssao {

inline constexpr double kTwoLayerSeparation = 0.25;
inline constexpr double kBackFaceGap = 1e-4;

} // namespace ssao
