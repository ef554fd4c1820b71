/** @file
 * shadowfit's GPU contract, written once for both languages: C++ includes this file
 * (<shadowfit/gpu_contract.h>) and so does every GLSL file of the library
 * (`#include "shadowfit/gpu_contract.h"`). Only `#define` lines, so it is valid C, C++ and GLSL.
 *
 * The defaults of every binding point the library's blocks, textures and images use. The texture
 * units sit together at 16..22, above the 0..15 where engines keep their materials' textures
 * (OpenGL 4.5 guarantees 80 combined units); the image unit is one of the 8 guaranteed, used
 * only inside fit(), which puts back what it found there. An engine
 * whose own bindings collide sets LightFitSettings::bindings (include/shadowfit/light_fitter.hpp):
 * the library builds its own programs with those, and LightFitter::glslDefines() gives the same
 * `#defines` to the engine's shaders, which then include shadowfit/lookup.glsl. The GLSL names
 * without _DEFAULT (SHADOWFIT_LIGHT_BINDING, ...) are the ones in use; they fall back to these.
 */
#ifndef SHADOWFIT_GPU_CONTRACT_H
#define SHADOWFIT_GPU_CONTRACT_H

/** Layers of a shadow-map set at most: the arrays of the light buffer and of the bounds buffer
 * (a point light's six faces with SHADOWFIT_MAX_LAYERS_PER_FACE each). */
#define SHADOWFIT_MAX_LAYERS 24
/** A sun's or a spot's partitions (or cascades) at most. */
#define SHADOWFIT_MAX_PARTITIONS 8
/** A point light's layers per cube face at most. */
#define SHADOWFIT_MAX_LAYERS_PER_FACE 4

/** Stabilize::Snap: steps of the crop's texel-size ladder per doubling (texels 2^(k / this)). */
#define SHADOWFIT_SNAP_STEPS_PER_OCTAVE 16

/** The light buffer (ShadowfitLight in shadowfit/light_space.glsl): a uniform block for every
 * reader, a storage block for the fit pass that writes it. */
#define SHADOWFIT_DEFAULT_LIGHT_BINDING 3
/** The reduction's bounds (shadowfit/bounds_buffer.glsl), a storage block. */
#define SHADOWFIT_DEFAULT_BOUNDS_BINDING 4
/** The reduction's input: the camera depth or the control texture. */
#define SHADOWFIT_DEFAULT_INPUT_UNIT 21
/** S' read raw by the fit-shadowed keep test (shadowfit/keep_pixel.glsl). */
#define SHADOWFIT_DEFAULT_COARSE_DEPTH_UNIT 22
/** The library's compute writes: the reduction's copy of the control texels (probe::setKeepReconstructedControl), the keep maps. */
#define SHADOWFIT_DEFAULT_CONTROL_IMAGE_UNIT 0

/* The lookup (shadowfit/lookup.glsl), bound by the engine: the shadow-map set as a
 * sampler2DArrayShadow (GL_COMPARE_REF_TO_TEXTURE, GL_LEQUAL, nearest), the same texture without
 * comparison for the filters, with comparison and GL_LINEAR for Castano's kernels, and S' with
 * comparison where lookups outside the fit ask it (OutsideFit::CoarseMap). */
#define SHADOWFIT_DEFAULT_SHADOW_MAP_UNIT 16    /**< the set, with comparison */
#define SHADOWFIT_DEFAULT_SHADOW_DEPTH_UNIT 17  /**< the set, raw (filters) */
#define SHADOWFIT_DEFAULT_SHADOW_LINEAR_UNIT 18 /**< the set, GL_LINEAR comparison (Castano) */
#define SHADOWFIT_DEFAULT_COARSE_MAP_UNIT 19    /**< S', with comparison (OutsideFit::CoarseMap) */
#define SHADOWFIT_DEFAULT_MOMENTS_UNIT 20       /**< the evsm filter's blurred moments of the set, GL_LINEAR */

/* The lamps (shadowfit/shadow_atlas.hpp, shadowfit/lamps.glsl): many spot and point lights in one
 * map, their records in storage blocks. */
/** Lamps a ShadowAtlas shadows at once at most (the reduction's per-tile list; the testbed's
 * metrics keep one bit per lamp in two words). */
#define SHADOWFIT_MAX_SHADOWED_LAMPS 64
#define SHADOWFIT_DEFAULT_LAMP_BINDING 20              /**< the Lamps block (shadowfit/lamps.glsl): each lamp's record */
#define SHADOWFIT_DEFAULT_LAMP_SLOT_BINDING 21         /**< LampSlotViews (shadowfit/lamp_slots.glsl): each slot's view */
#define SHADOWFIT_DEFAULT_LAMP_FACE_VIEWS_BINDING 22   /**< fit-atlas's reduction: the faces' whole views */
#define SHADOWFIT_DEFAULT_LAMP_FACE_BOUNDS_BINDING 23  /**< fit-atlas's reduction: its figures per face */
#define SHADOWFIT_DEFAULT_LAMP_COUNTERS_BINDING 24     /**< fit-atlas's allocation: slots filled, cache hits */
#define SHADOWFIT_DEFAULT_LAMP_COARSE_SLOT_BINDING 25  /**< fit-atlas +shadowed: the coarse S' atlas's records */
#define SHADOWFIT_DEFAULT_LAMP_MAP_UNIT 23             /**< the lamps' map, GL_LINEAR comparison */
#define SHADOWFIT_DEFAULT_LAMP_CACHE_UNIT 24           /**< the slot cache's copy source, inside the caster passes only */
#define SHADOWFIT_DEFAULT_LAMP_DEPTH_UNIT 25           /**< the lamps' map, raw and nearest (the filters) */
/** Uniform locations in the engine's lamp caster programs (shadowfit/lamp_caster.glsl): the slot
 * record drawn and whether the static casters are. */
#define SHADOWFIT_DEFAULT_LAMP_CASTER_SLOT_LOCATION 28   /**< int: the slot record the pass draws */
#define SHADOWFIT_DEFAULT_LAMP_CASTER_STATIC_LOCATION 29 /**< int: 1 while the static casters are drawn */

/* The light block's flags word (ShadowfitLight.flags in shadowfit/light_space.glsl). */
#define SHADOWFIT_FLAG_LINEAR_DEPTH 1u  /**< the map stores linear light depth (LightDepth::Linear, thesis 3.3) */
#define SHADOWFIT_FLAG_PERSPECTIVE 2u   /**< the scene fit is a perspective projection (spot, point) */
#define SHADOWFIT_FLAG_CUBE_FACES 4u    /**< the layers are a point light's six cube faces */
#define SHADOWFIT_FLAG_LIGHT_TILES 8u   /**< the fit pass chose light-space tiles this frame (K > 1) */
#define SHADOWFIT_FLAG_WARPED 16u       /**< lispsm's map: texel sizes vary over it, taken from the matrix */
#define SHADOWFIT_FLAG_RECEIVER_PLANE 32u  /**< ShadowBias::receiverPlane: compare against the receiver's plane at the texel's centre */
/* A layer's flags (ShadowfitLayer.flags). */
#define SHADOWFIT_LAYER_USED 1u    /**< the layer is drawn and looked up */
#define SHADOWFIT_LAYER_FITTED 2u  /**< its crop is fitted (else the scene fit's identity) */

/* The fit pass's partition layouts (PartitionLayout in shadowfit/light_fit_settings.hpp). */
#define SHADOWFIT_LAYOUT_DEPTH 0        /**< SDSM's log split of the kept view-depth range */
#define SHADOWFIT_LAYOUT_LIGHT_TILES 1  /**< a grid of light-space tiles over the kept box */
#define SHADOWFIT_LAYOUT_ADAPTIVE 2     /**< per frame, tiles where the depth partitions overlap */

/* Uniform locations of the library's compute passes, set by the C++ that dispatches them. The
 * reduction (reduce.comp) and the counting grid (caster_grid.comp) share the first four. */
#define SHADOWFIT_LOC_WORLD_FROM_CAMERA_CLIP 0  /**< mat4: the camera's clip -> world */
#define SHADOWFIT_LOC_TILE_PIXELS 1             /**< ivec2: pixels per invocation (reduce.comp) */
#define SHADOWFIT_LOC_LIGHT_CLIP_FROM_WORLD 2   /**< mat4: the scene fit's clip <- world */
#define SHADOWFIT_LOC_LIGHT_VIEW_Z_ROW 3        /**< vec4: the scene fit's view z row */
#define SHADOWFIT_LOC_KEEP_ALL 4                /**< reduce.comp, int: 1 keeps every visible pixel (fit-shadowed with S' skipped) */
#define SHADOWFIT_LOC_CROP_SETTINGS 0           /**< fit.comp, vec4: resolution, padding, tight depth, min extent */
#define SHADOWFIT_LOC_PARTITION_LAYOUT 1        /**< fit.comp, int: a SHADOWFIT_LAYOUT_* */
#define SHADOWFIT_LOC_STABILIZE 2               /**< fit.comp, int: 1 snap, 0 free */
/* The lamps' compute passes (shadowfit/lamp_reduce.comp, lamp_allocate.comp, lamp_cache_copy.vert). */
#define SHADOWFIT_LOC_LAMP_WORLD_FROM_CLIP 0  /**< lamp_reduce.comp, mat4: the camera's clip -> world */
#define SHADOWFIT_LOC_LAMP_IMAGE_SIZE 1       /**< lamp_reduce.comp, ivec2: the camera depth's size */
#define SHADOWFIT_LOC_LAMP_EYE 2              /**< lamp_reduce.comp, vec3: the camera's position */
#define SHADOWFIT_LOC_LAMP_ONLY 3             /**< lamp_reduce.comp, int: -1 every lamp, k lamp k alone */
#define SHADOWFIT_LOC_LAMP_ATLAS_SIDE 0       /**< lamp_allocate.comp, int */
#define SHADOWFIT_LOC_LAMP_CACHE_ON 1         /**< lamp_allocate.comp, int: mark the slots the cache holds */
#define SHADOWFIT_LOC_LAMP_HOLD_STILL 2       /**< lamp_allocate.comp, int: snapped crops, hysteresis */
#define SHADOWFIT_LOC_LAMP_CACHE_STORING 0    /**< lamp_cache_copy.vert, int: 0 restore, 1 store */

#endif
