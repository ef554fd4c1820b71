// Post-filtering of shadow-map comparisons (thesis §4.3): bilinear from one gather, N x N PCF (a
// box of N bilinear taps) and its Gaussian-weighted variant, all built from textureGather:
// ((N + 1) / 2)^2 gathers cover the (N + 1) x (N + 1) texels of the footprint, instead of N^2
// separate taps. Each texel is compared against the receiver's plane continued under that texel
// (receiver-plane depth bias, `depthPerTexel` = d depth / d texel), so a wide footprint needs no
// wider bias: a flat receiver compares equal to itself everywhere in the footprint, and a caster
// touching it (a contact line) still shadows. Gather of raw depth (component 0) then four
// comparisons is the GLSL form of the thesis' Gather + compare. Maps are layers of array textures
// (a single map is a set of one layer): `uv` is (u, v, layer). A footprint never reads past the
// layer's edge: texels outside it carry no weight (the filters renormalise over the rest), and
// Castano's taps stay inside. Repeating the edge texel there (GL_CLAMP_TO_EDGE) and comparing it
// against the receiver's plane continued past the edge drew dotted false shadows along layer
// edges on lit ground; reading a border as lit would instead lighten shadows that reach the edge.

// d depth / d texel along a receiver's plane from two tangent steps `a` and `b` in the map's NDC
// (xy) and depth (z), `texelsPerNdc` the map's texels per NDC unit; 0 where the plane is edge-on.
vec2 shadowfitDepthPerTexel(vec3 a, vec3 b, float texelsPerNdc) {
  vec2 au = a.xy * texelsPerNdc, bu = b.xy * texelsPerNdc;
  float det = au.x * bu.y - au.y * bu.x;
  if (abs(det) < 1e-6) return vec2(0.0);
  return vec2(a.z * bu.y - b.z * au.y, b.z * au.x - a.z * bu.x) / det;
}

// 1 for a texel index inside lo..hi-1, else 0.
float shadowfitInside(float texel, float lo, float hi) { return texel >= lo && texel < hi ? 1.0 : 0.0; }

// Weight of footprint column k (texel base + k) for a sample at fraction f past texel `base`.
// Box: N bilinear taps at offsets -r..r give (1 - f), 1, ..., 1, f. Gaussian: exp(-d^2 / 2s^2)
// of the distance d = k - f from the sample to the texel centre, s = N / 4.
float shadowfitFilterWeight(int k, float f, int r, bool gaussian, float sigma) {
  if (gaussian) {
    float d = float(k) - f;
    return exp(-d * d / (2.0 * sigma * sigma));
  }
  if (k == -r) return 1.0 - f;
  if (k == r + 1) return f;
  return 1.0;
}

// 1 if the texel at `offset` texels from the sample is not in front of the receiver plane there.
float shadowfitPasses(float stored, float reference, vec2 depthPerTexel, vec2 offset) {
  return reference + dot(depthPerTexel, offset) <= stored ? 1.0 : 0.0;
}
// The filters sum the weight of the texels that block (1 - passes), not of those that pass: a
// footprint where every texel passes is then exactly 1, not 1 within a rounding of the weights.

// The filtered fraction of the footprint that passes the depth test (1 lit, 0 shadowed) for
// `n` odd: 1 is bilinear, 3..9 PCF. `uv.xy` in [0, 1], `reference` the receiver's depth at uv.
// Only the texels of `rect` (lo.xy, hi.xy in texels of the layer: a whole layer, or a lamp's slot
// in an atlas) carry weight.
float shadowfitFilteredShadowIn(sampler2DArray depthMap, vec3 uv, vec4 rect, float reference, vec2 depthPerTexel, int n,
                                bool gaussian) {
  vec2 size = vec2(textureSize(depthMap, 0).xy);
  vec2 t = uv.xy * size - 0.5;  // in texel-centre coordinates
  vec2 base = floor(t);
  vec2 f = t - base;
  int r = (n - 1) / 2;
  float sigma = float(n) / 4.0;
  float blocked = 0.0, total = 0.0;
  for (int j = -r; j <= r; j += 2) {
    float wy0 = shadowfitFilterWeight(j, f.y, r, gaussian, sigma) * shadowfitInside(base.y + float(j), rect.y, rect.w);
    float wy1 = shadowfitFilterWeight(j + 1, f.y, r, gaussian, sigma) * shadowfitInside(base.y + float(j + 1), rect.y, rect.w);
    for (int i = -r; i <= r; i += 2) {
      float wx0 = shadowfitFilterWeight(i, f.x, r, gaussian, sigma) * shadowfitInside(base.x + float(i), rect.x, rect.z);
      float wx1 = shadowfitFilterWeight(i + 1, f.x, r, gaussian, sigma) * shadowfitInside(base.x + float(i + 1), rect.x, rect.z);
      // Sampled at the shared corner of texels (base + (i, j)) .. (base + (i + 1, j + 1)); the
      // components are (i, j+1), (i+1, j+1), (i+1, j), (i, j).
      vec4 d = textureGather(depthMap, vec3((base + vec2(i, j) + 1.0) / size, uv.z), 0);
      vec2 o = vec2(i, j) - f;  // offset of texel (i, j) from the sample
      blocked += (1.0 - shadowfitPasses(d.w, reference, depthPerTexel, o)) * wx0 * wy0 +
                 (1.0 - shadowfitPasses(d.z, reference, depthPerTexel, o + vec2(1.0, 0.0))) * wx1 * wy0 +
                 (1.0 - shadowfitPasses(d.x, reference, depthPerTexel, o + vec2(0.0, 1.0))) * wx0 * wy1 +
                 (1.0 - shadowfitPasses(d.y, reference, depthPerTexel, o + vec2(1.0, 1.0))) * wx1 * wy1;
      total += (wx0 + wx1) * (wy0 + wy1);
    }
  }
  return total > 0.0 ? 1.0 - blocked / total : 1.0;
}

// Over the whole layer.
float shadowfitFilteredShadow(sampler2DArray depthMap, vec3 uv, float reference, vec2 depthPerTexel, int n, bool gaussian) {
  return shadowfitFilteredShadowIn(depthMap, uv, vec4(vec2(0.0), vec2(textureSize(depthMap, 0).xy)), reference, depthPerTexel, n,
                                   gaussian);
}

// The same filter from one texelFetch per footprint texel: the reference the tests hold the
// gather version to.
float shadowfitFilteredShadowByFetch(sampler2DArray depthMap, vec3 uv, float reference, vec2 depthPerTexel, int n,
                                     bool gaussian) {
  ivec2 isize = textureSize(depthMap, 0).xy;
  int layer = int(uv.z);
  vec2 t = uv.xy * vec2(isize) - 0.5;
  vec2 base = floor(t);
  vec2 f = t - base;
  int r = (n - 1) / 2;
  float sigma = float(n) / 4.0;
  float blocked = 0.0, total = 0.0;
  for (int j = -r; j <= r + 1; ++j) {
    for (int i = -r; i <= r + 1; ++i) {
      ivec2 texel = ivec2(base) + ivec2(i, j);
      if (any(lessThan(texel, ivec2(0))) || any(greaterThanEqual(texel, isize))) continue;  // past the layer
      float w = shadowfitFilterWeight(i, f.x, r, gaussian, sigma) * shadowfitFilterWeight(j, f.y, r, gaussian, sigma);
      blocked += w * (1.0 - shadowfitPasses(texelFetch(depthMap, ivec3(texel, layer), 0).r, reference, depthPerTexel,
                                            vec2(i, j) - f));
      total += w;
    }
  }
  return total > 0.0 ? 1.0 - blocked / total : 1.0;
}

// Castaño's kernels (The Witness; MJP's "OptimizedPCF"): a smooth 5x5 or 7x7 filter from 9 or 16
// hardware-bilinear comparisons (a sampler2DShadow with GL_LINEAR), each tap placed and weighted
// so the bilinear weights add up to the kernel. Each tap compares against the receiver plane at
// the tap's centre. `n` is 5 or 7.
float shadowfitCastanoTap(sampler2DArrayShadow linearMap, vec2 baseTexel, vec2 offset, vec2 sampleTexel, float layer,
                          float reference, vec2 depthPerTexel, vec2 size, vec4 rect) {
  // In texel units, centres at +0.5; kept where the bilinear tap reads only the rect's texels.
  vec2 texel = clamp(baseTexel + offset, rect.xy + 0.5, rect.zw - 0.5);
  float planeReference = reference + dot(depthPerTexel, texel - sampleTexel);
  return texture(linearMap, vec4(texel / size, layer, planeReference));
}

// Within `rect` (texels of the layer, as shadowfitFilteredShadowIn).
float shadowfitCastanoShadowIn(sampler2DArrayShadow linearMap, vec3 uv, vec4 rect, float reference, vec2 depthPerTexel, int n) {
  vec2 size = vec2(textureSize(linearMap, 0).xy);
  vec2 sampleTexel = uv.xy * size;
  vec2 base = floor(sampleTexel + 0.5);
  vec2 st = sampleTexel + 0.5 - base;
  base -= 0.5;
  float blocked = 0.0;  // weight of the taps' blocked fractions (as the filters above)
  if (n == 5) {
    vec3 w[2], o[2];
    for (int a = 0; a < 2; ++a) {
      float s = st[a];
      w[a] = vec3(4.0 - 3.0 * s, 7.0, 1.0 + 3.0 * s);
      o[a] = vec3((3.0 - 2.0 * s) / w[a].x - 2.0, (3.0 + s) / w[a].y, s / w[a].z + 2.0);
    }
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 3; ++i)
        blocked += w[0][i] * w[1][j] *
                   (1.0 - shadowfitCastanoTap(linearMap, base, vec2(o[0][i], o[1][j]), sampleTexel, uv.z, reference,
                                              depthPerTexel, size, rect));
    return 1.0 - blocked / 144.0;
  }
  vec4 w[2], o[2];
  for (int a = 0; a < 2; ++a) {
    float s = st[a];
    w[a] = vec4(5.0 * s - 6.0, 11.0 * s - 28.0, -(11.0 * s + 17.0), -(5.0 * s + 1.0));
    o[a] = vec4((4.0 * s - 5.0) / w[a].x - 3.0, (4.0 * s - 16.0) / w[a].y - 1.0, -(7.0 * s + 5.0) / w[a].z + 1.0,
                -s / w[a].w + 3.0);
  }
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i)
      blocked += w[0][i] * w[1][j] *
                 (1.0 - shadowfitCastanoTap(linearMap, base, vec2(o[0][i], o[1][j]), sampleTexel, uv.z, reference,
                                            depthPerTexel, size, rect));
  return 1.0 - blocked / 2704.0;
}

// Over the whole layer.
float shadowfitCastanoShadow(sampler2DArrayShadow linearMap, vec3 uv, float reference, vec2 depthPerTexel, int n) {
  return shadowfitCastanoShadowIn(linearMap, uv, vec4(vec2(0.0), vec2(textureSize(linearMap, 0).xy)), reference, depthPerTexel, n);
}
