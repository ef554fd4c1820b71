// fit-atlas's figures per lamp and cube face (lamp k, face f at 6 k + f): the faces' whole views
// and what the one reduction (lamp_reduce.comp) gathered in them, which lamp_allocate.comp turns
// into slots. Mirrored by src/lamps/lamp_slot_gpu.hpp (FaceBoundsGpu, std430).
#define LAMP_DEMAND_BINS 24  // log2(side) from 4 to 16 in half octaves; mirrors kLampDemandBins
// The faces' whole views, unpadded: depth 0..1 over the reach (lampFaceView).
#include "shadowfit/bindings.glsl"
layout(std430, binding = SHADOWFIT_LAMP_FACE_VIEWS_BINDING) readonly buffer LampFaceViews { mat4 lampFaceViews[]; };
struct LampFaceBounds {
  uint minBits[2];  // the kept pixels' box in the face's whole view, as ordered bits
  uint maxBits[2];
  uint count;       // kept pixels
  uint demanded;    // of them, those with a demand (their neighbours on the same surface)
  uint unused[2];
  uint demand[LAMP_DEMAND_BINS];  // bin b: the face side 2^(4 + (b + 1) / 2) gives such a pixel a texel
};
#ifndef LAMP_FACES_ACCESS
#define LAMP_FACES_ACCESS readonly
#endif
layout(std430, binding = SHADOWFIT_LAMP_FACE_BOUNDS_BINDING) LAMP_FACES_ACCESS buffer LampFaceBoundsBuffer { LampFaceBounds faceBounds[]; };

// The bounds' float-as-ordered-uint atomics: the library's (shadowfitOrderedBits,
// shadowfitFloatFromOrderedBits), as the sun's reduction uses them.
#include "shadowfit/light_crop.glsl"
