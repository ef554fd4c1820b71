// A small engine that adopts shadowfit::core: its own headless context, its own procedural scene
// (a box over a ground plane, the testbed's "box" scene), its own shaders (each including the
// library's GLSL, resolved by the library's preprocess()), and the frame loop of
// docs/guide/engine.md: the sun through a LightFitter, 16 lamps (12 point, 4 spot) through one
// ShadowAtlas, shaded in one pass. Writes the image (PPM) and, as a tool would, the fitted layers
// read back (JSON, the schema of `shadowfit render`'s layers.json), and checks every lamp's shadow
// against a ray cast on the CPU (lamp_truth.hpp).
//   engine_example [--technique TECH@[Kx]RES[/FILTER][+FLAG...]] [--lamp-technique RULE@SIDE[/FILTER][+FLAG...]] [--out DIR]
// the library's own grammar (shadowfit/names.hpp), as an engine's config file might spell them.
#include "lamp_truth.hpp"

#include <shadowfit/light_fitter.hpp>
#include <shadowfit/light_fitter_probe.hpp>
#include <shadowfit/names.hpp>
#include <shadowfit/shadow_atlas.hpp>

#include <epoxy/egl.h>  // libepoxy, the loader the core links, resolves EGL and GL alike
#include <epoxy/gl.h>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

constexpr int kWidth = 320, kHeight = 180;

// ---- context: Mesa's surfaceless EGL platform (llvmpipe or a GPU), else the default display ----
void makeContext() {
  const char* extensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  EGLDisplay display = extensions && std::strstr(extensions, "EGL_MESA_platform_surfaceless")
                           ? eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr)
                           : EGL_NO_DISPLAY;
  if (display == EGL_NO_DISPLAY) display = eglGetDisplay(EGL_DEFAULT_DISPLAY);
  if (!eglInitialize(display, nullptr, nullptr) || !eglBindAPI(EGL_OPENGL_API))
    throw std::runtime_error("no EGL display with desktop OpenGL");
  const EGLint configAttributes[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
  EGLConfig config = nullptr;
  EGLint count = 0;
  eglChooseConfig(display, configAttributes, &config, 1, &count);
  const EGLint contextAttributes[] = {EGL_CONTEXT_MAJOR_VERSION, 4, EGL_CONTEXT_MINOR_VERSION, 5,
                                      EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
  EGLContext context = eglCreateContext(display, count > 0 ? config : nullptr, EGL_NO_CONTEXT, contextAttributes);
  if (context == EGL_NO_CONTEXT || !eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context))
    throw std::runtime_error("no surfaceless OpenGL 4.5 core context");
}

// ---- shaders: the engine's files, through the fitter's preprocess() (its defines after
// #version, the library's includes resolved) ----
std::string readFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// `library` is the fitter or the atlas (whichever's GLSL the program includes: their preprocess()).
template <typename Library>
GLuint buildProgram(const Library& library, const std::string& vertex, const std::string& fragment) {
  const GLuint program = glCreateProgram();
  for (auto [type, name] : {std::pair{GL_VERTEX_SHADER, vertex}, {GL_FRAGMENT_SHADER, fragment}}) {
    const std::string text = library.preprocess(readFile(std::string(EXAMPLE_SHADER_DIR) + "/" + name));
    if (const char* dump = std::getenv("SHADOWFIT_DUMP_SHADERS"))  // for a reference-compiler check
      std::ofstream(std::string(dump) + "/example-" + std::to_string(std::hash<std::string>{}(text)) + "-" + name) << text;
    const GLuint shader = glCreateShader(type);
    const char* source = text.c_str();
    glShaderSource(shader, 1, &source, nullptr);
    glCompileShader(shader);
    GLint ok = 0;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
      char log[4096] = {};
      glGetShaderInfoLog(shader, sizeof(log), nullptr, log);
      throw std::runtime_error(name + ": " + log);
    }
    glAttachShader(program, shader);
  }
  glLinkProgram(program);
  GLint linked = 0;
  glGetProgramiv(program, GL_LINK_STATUS, &linked);
  if (!linked) throw std::runtime_error("cannot link " + vertex + " + " + fragment);
  return program;
}

// ---- the scene: ground [-5, 5]^2 at y = 0 and a unit box centred at (0, 1.5, 0) ----
struct Vertex {
  glm::vec3 position, normal;
};

void addQuad(std::vector<Vertex>& v, glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 d) {
  const glm::vec3 n = glm::normalize(glm::cross(b - a, c - a));
  for (const glm::vec3& p : {a, b, c, a, c, d}) v.push_back({p, n});
}

std::vector<Vertex> makeScene() {
  std::vector<Vertex> v;
  addQuad(v, {-5, 0, 5}, {5, 0, 5}, {5, 0, -5}, {-5, 0, -5});
  auto p = [](float x, float y, float z) { return glm::vec3(0.5f * x, 1.5f + 0.5f * y, 0.5f * z); };
  addQuad(v, p(-1, -1, 1), p(1, -1, 1), p(1, 1, 1), p(-1, 1, 1));
  addQuad(v, p(1, -1, -1), p(-1, -1, -1), p(-1, 1, -1), p(1, 1, -1));
  addQuad(v, p(1, -1, 1), p(1, -1, -1), p(1, 1, -1), p(1, 1, 1));
  addQuad(v, p(-1, -1, -1), p(-1, -1, 1), p(-1, 1, 1), p(-1, 1, -1));
  addQuad(v, p(-1, 1, 1), p(1, 1, 1), p(1, 1, -1), p(-1, 1, -1));
  addQuad(v, p(-1, -1, -1), p(1, -1, -1), p(1, -1, 1), p(-1, -1, 1));
  return v;
}

GLuint depthTexture2D(int w, int h) {
  GLuint t = 0;
  glCreateTextures(GL_TEXTURE_2D, 1, &t);
  glTextureStorage2D(t, 1, GL_DEPTH_COMPONENT32F, w, h);
  return t;
}

void writeLayers(const std::string& path, const std::vector<shadowfit::LightLayer>& layers) {
  std::ofstream out(path);
  out << "{\"frames\": [{\"time\": 0, \"layers\": [";
  for (std::size_t k = 0; k < layers.size(); ++k) {
    const shadowfit::LightCrop& c = layers[k].crop;
    char text[320];
    std::snprintf(text, sizeof(text), "%s{\"used\": %s, \"fitted\": %s, \"scale\": [%.9g, %.9g, %.9g], \"bias\": [%.9g, %.9g, %.9g]}",
                  k ? ", " : "", layers[k].used ? "true" : "false", c.fitted ? "true" : "false", c.scale.x, c.scale.y,
                  c.scale.z, c.bias.x, c.bias.y, c.bias.z);
    out << text;
  }
  out << "]}]}\n";
  if (!out.flush()) throw std::runtime_error("cannot write " + path);
}

void writePpm(const std::string& path) {
  std::vector<unsigned char> rgb(static_cast<std::size_t>(kWidth * kHeight * 3));
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, kWidth, kHeight, GL_RGB, GL_UNSIGNED_BYTE, rgb.data());
  std::ofstream out(path, std::ios::binary);
  out << "P6\n" << kWidth << " " << kHeight << "\n255\n";
  for (int y = kHeight - 1; y >= 0; --y) out.write(reinterpret_cast<const char*>(&rgb[static_cast<std::size_t>(y * kWidth * 3)]), kWidth * 3);
  if (!out.flush()) throw std::runtime_error("cannot write " + path);
}

// The example's options over the library's defaults (fit-shadowed, pcf3 for the sun; fit-atlas
// at 4096 for the lamps).
struct ExampleOptions {
  shadowfit::LightFitSettings sun;
  shadowfit::LampShadowSettings lamps;
  std::string out = ".";
};
ExampleOptions parseOptions(int argc, char** argv) {
  ExampleOptions o;
  o.sun = shadowfit::parseTechniqueEntry("fit-shadowed@512/pcf3").appliedTo(o.sun);
  o.lamps = *shadowfit::parseLampShadows("fit-atlas@4096");
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string option = argv[i], value = argv[i + 1];
    if (option == "--technique") {
      o.sun = shadowfit::parseTechniqueEntry(value).appliedTo(o.sun);  // throws, naming the entry
    } else if (option == "--lamp-technique") {
      const std::optional<shadowfit::LampShadowSettings> lamps = shadowfit::parseLampShadows(value);
      if (!lamps) throw std::invalid_argument("'" + value + "' is no lamps' technique (per-light, atlas, fit-atlas, none)");
      o.lamps = *lamps;
    } else if (option == "--out") {
      o.out = value;
    } else {
      throw std::invalid_argument("unknown option " + option + " " + value);
    }
  }
  return o;
}

// 16 lamps around the box: 12 point lights in a ring at two heights and 4 spots from the corners
// aimed at the box.
std::vector<ExampleLamp> makeLamps() {
  std::vector<ExampleLamp> lamps;
  for (int i = 0; i < 12; ++i) {
    const float a = 6.2831853f * static_cast<float>(i) / 12.0f;
    lamps.push_back({glm::vec3(3.2f * std::cos(a), i % 2 ? 3.0f : 2.2f, 3.2f * std::sin(a)), 6.0f});
  }
  for (float x : {-3.5f, 3.5f})
    for (float z : {-3.5f, 3.5f}) {
      const glm::vec3 at(x, 5.0f, z);
      lamps.push_back({at, 10.0f, glm::normalize(glm::vec3(0.0f, 1.0f, 0.0f) - at), std::cos(0.61f)});
    }
  return lamps;
}

shadowfit::Light toLight(const ExampleLamp& l) {
  shadowfit::Light light;
  light.type = l.cosOuter < -1.0f ? shadowfit::LightType::Point : shadowfit::LightType::Spot;
  light.wsPosition = l.position;
  light.wsDirection = l.direction;
  light.range = l.range;
  light.outerHalfAngle = l.cosOuter < -1.0f ? 0.55f : std::acos(l.cosOuter);
  light.innerHalfAngle = light.outerHalfAngle * 0.8f;
  return light;
}

// The shading program's lamp uniforms: where each lamp is and its index in the atlas's lookup.
void setLampUniforms(GLuint program, const std::vector<ExampleLamp>& lamps, const shadowfit::ShadowAtlas& atlas,
                     const std::vector<shadowfit::LampId>& ids) {
  for (std::size_t k = 0; k < lamps.size(); ++k) {
    const GLint i = static_cast<GLint>(k);
    glProgramUniform4f(program, 3 + i, lamps[k].position.x, lamps[k].position.y, lamps[k].position.z, lamps[k].range);
    glProgramUniform4f(program, 19 + i, lamps[k].direction.x, lamps[k].direction.y, lamps[k].direction.z, lamps[k].cosOuter);
    glProgramUniform1i(program, 35 + i, atlas.shaderIndex(ids[k]));
  }
}

// Every lamp's shadow, as the shading pass wrote it, against rays; prints the agreement.
bool checkLamps(GLuint cameraDepth, GLuint lampBits, const glm::mat4& clipFromWorld, const std::vector<ExampleLamp>& lamps) {
  std::vector<float> depth(static_cast<std::size_t>(kWidth * kHeight));
  std::vector<std::uint32_t> bits(depth.size());
  glGetTextureImage(cameraDepth, 0, GL_DEPTH_COMPONENT, GL_FLOAT, static_cast<GLsizei>(depth.size() * sizeof(float)), depth.data());
  glGetTextureImage(lampBits, 0, GL_RED_INTEGER, GL_UNSIGNED_INT, static_cast<GLsizei>(bits.size() * 4), bits.data());
  const LampAgreement a = checkLampShadows(depth, bits, kWidth, kHeight, clipFromWorld, lamps, glm::vec3(-0.5f, 1.0f, -0.5f),
                                           glm::vec3(0.5f, 2.0f, 0.5f));
  std::printf("engine_example: lamps: %zu lamps, %lld (pixel, lamp) receivers (%lld shadowed by rays), shadow test against "
              "rays %.3f%% mismatch (%lld pairs), receivers disagreeing %lld\n",
              lamps.size(), a.receivers, a.shadowed, 100.0 * a.mismatch(), a.disagreements, a.receiverMismatch);
  return a.receivers > 0 && a.shadowed > 0;
}

// The scene's vertices in a buffer, bound as the vertex array every pass draws.
void uploadScene(const std::vector<Vertex>& scene) {
  GLuint vao = 0, vbo = 0;
  glCreateBuffers(1, &vbo);
  glNamedBufferStorage(vbo, static_cast<GLsizeiptr>(scene.size() * sizeof(Vertex)), scene.data(), 0);
  glCreateVertexArrays(1, &vao);
  glVertexArrayVertexBuffer(vao, 0, vbo, 0, sizeof(Vertex));
  for (GLuint a : {0u, 1u}) {
    glEnableVertexArrayAttrib(vao, a);
    glVertexArrayAttribFormat(vao, a, 3, GL_FLOAT, GL_FALSE, a * sizeof(glm::vec3));
    glVertexArrayAttribBinding(vao, a, 0);
  }
  glBindVertexArray(vao);
}

// The camera's depth (the pre-pass writes it, fit() reads it, shading tests against it), colour,
// and the shading pass's lamp bits (shade.frag).
struct CameraTargets {
  GLuint depth = 0, color = 0, lampBits = 0, depthFramebuffer = 0, colorFramebuffer = 0;
};
CameraTargets makeCameraTargets() {
  CameraTargets t;
  t.depth = depthTexture2D(kWidth, kHeight);
  glCreateTextures(GL_TEXTURE_2D, 1, &t.color);
  glTextureStorage2D(t.color, 1, GL_RGBA8, kWidth, kHeight);
  glCreateFramebuffers(1, &t.depthFramebuffer);
  glNamedFramebufferTexture(t.depthFramebuffer, GL_DEPTH_ATTACHMENT, t.depth, 0);
  glCreateFramebuffers(1, &t.colorFramebuffer);
  glNamedFramebufferTexture(t.colorFramebuffer, GL_COLOR_ATTACHMENT0, t.color, 0);
  glNamedFramebufferTexture(t.colorFramebuffer, GL_DEPTH_ATTACHMENT, t.depth, 0);
  glCreateTextures(GL_TEXTURE_2D, 1, &t.lampBits);
  glTextureStorage2D(t.lampBits, 1, GL_R32UI, kWidth, kHeight);
  glNamedFramebufferTexture(t.colorFramebuffer, GL_COLOR_ATTACHMENT1, t.lampBits, 0);
  const GLenum buffers[] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};
  glNamedFramebufferDrawBuffers(t.colorFramebuffer, 2, buffers);
  return t;
}

}  // namespace

// The engine's programs: its camera depth, the sun's casters, the lamps' casters, shading.
struct Programs {
  GLuint depth = 0, caster = 0, lampCaster = 0, shade = 0;
};

// ---- one frame, as an engine runs it every frame: the sun's fitter calls, then the atlas's ----
void renderFrame(shadowfit::LightFitter& fitter, shadowfit::ShadowAtlas& atlas, const Programs& programs,
                 const CameraTargets& camera, const shadowfit::LightTransform& sunFit, const shadowfit::ShadowAtlas::Frame& view,
                 const std::vector<ExampleLamp>& lamps, const std::vector<shadowfit::LampId>& ids, const std::function<void()>& draw) {
  const auto drawCasters = [&](int layer) {
    glUseProgram(programs.caster);
    glProgramUniform1i(programs.caster, 1, layer);
    draw();
  };
  // Every caster of the example is static: each lamp pass draws them all on its Static call.
  const auto drawLampCasters = [&](const shadowfit::LampCasterPass& pass) {
    glUseProgram(programs.lampCaster);
    pass.bind();
    if (pass.casters == shadowfit::LampCasterPass::Casters::Static) draw();
  };
  // 1. The scene fit of the sun and the camera; the lamps' reach and coverage.
  fitter.beginFrame(sunFit, view.cameraClipFromWorld);
  atlas.beginFrame(view);
  setLampUniforms(programs.shade, lamps, atlas, ids);  // which lamps are shadowed this frame, and where in the lookup
  // 2. S' (fit-shadowed, fit-atlas +shadowed; no passes otherwise).
  for (const shadowfit::CasterPass& pass : fitter.casterPasses(shadowfit::CasterStage::Coarse)) {
    pass.bind();
    drawCasters(pass.layer);
  }
  atlas.drawCasters(shadowfit::CasterStage::Coarse, drawLampCasters);
  // 3. The camera's depth, then the reductions and the crops on the GPU (nothing read back).
  glBindFramebuffer(GL_FRAMEBUFFER, camera.depthFramebuffer);
  glViewport(0, 0, kWidth, kHeight);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glClear(GL_DEPTH_BUFFER_BIT);
  glUseProgram(programs.depth);
  glProgramUniformMatrix4fv(programs.depth, 0, 1, GL_FALSE, glm::value_ptr(view.cameraClipFromWorld));
  draw();
  fitter.fit(camera.depth, kWidth, kHeight);
  atlas.fit(camera.depth, kWidth, kHeight);
  // 4. The shadow passes: every layer of the sun's set through its crop, every lamp face's slot.
  for (const shadowfit::CasterPass& pass : fitter.casterPasses(shadowfit::CasterStage::Shadow)) {
    pass.bind();
    drawCasters(pass.layer);
  }
  atlas.drawCasters(shadowfit::CasterStage::Shadow, drawLampCasters);
  glDisable(GL_DEPTH_CLAMP);
  glDisable(GL_POLYGON_OFFSET_FILL);
  for (GLenum d = 0; d < 4; ++d) glDisable(GL_CLIP_DISTANCE0 + d);
  // 5. Shading: both lookups bound, shadowfitVisibility() and shadowfitLampShadow() in one shader.
  glBindFramebuffer(GL_FRAMEBUFFER, camera.colorFramebuffer);
  glViewport(0, 0, kWidth, kHeight);
  const float sky[4] = {0.5f, 0.62f, 0.8f, 1.0f};
  const GLuint none[4] = {0, 0, 0, 0};
  glClearBufferfv(GL_COLOR, 0, sky);
  glClearBufferuiv(GL_COLOR, 1, none);
  glDepthFunc(GL_LEQUAL);
  fitter.bindLookup();
  atlas.bindLookup();
  glUseProgram(programs.shade);
  glProgramUniformMatrix4fv(programs.shade, 0, 1, GL_FALSE, glm::value_ptr(view.cameraClipFromWorld));
  draw();
}

int main(int argc, char** argv) try {
  const ExampleOptions options = parseOptions(argc, argv);
  const std::string& out = options.out;
  makeContext();
  glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE);  // the library's clip-space convention

  // Scene, camera, sun and lamps. The camera's far plane reaches the farthest corner of the scene.
  const std::vector<Vertex> scene = makeScene();
  shadowfit::Aabb bounds;
  for (const Vertex& v : scene) bounds.extend(v.position);
  const glm::vec3 eye(0, 9, 5);
  float farthest = 1.0f;
  for (const glm::vec3& c : bounds.corners()) farthest = std::max(farthest, glm::length(c - eye));
  const float farPlane = farthest * 1.01f, nearPlane = std::max(0.02f, farPlane * 1e-4f);
  const glm::mat4 clipFromWorld = glm::perspectiveRH_ZO(glm::radians(50.0f), float(kWidth) / kHeight, nearPlane, farPlane) *
                                  glm::lookAtRH(eye, eye + glm::normalize(-eye), glm::vec3(0, 1, 0));  // at the origin
  shadowfit::Light sun;
  sun.wsDirection = glm::normalize(glm::vec3(0.35f, -1.0f, 0.25f));
  const std::vector<ExampleLamp> lamps = makeLamps();

  uploadScene(scene);
  const auto draw = [&] { glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(scene.size())); };

  // The library: one fitter for the sun (its set, S' and the lookup's samplers) and one atlas for
  // every lamp (its map and records); the engine owns its programs and the camera targets.
  shadowfit::LightFitter fitter(options.sun);
  shadowfit::ShadowAtlas atlas(options.lamps);
  std::vector<shadowfit::LampId> ids;
  for (const ExampleLamp& lamp : lamps) ids.push_back(atlas.addLamp(toLight(lamp)));
  const Programs programs{buildProgram(fitter, "depth.vert", "depth.frag"), buildProgram(fitter, "caster.vert", "caster.frag"),
                          buildProgram(atlas, "lamp_caster.vert", "depth.frag"), buildProgram(fitter, "shade.vert", "shade.frag")};
  const CameraTargets camera = makeCameraTargets();
  glProgramUniform3fv(programs.shade, 2, 1, glm::value_ptr(-sun.wsDirection));

  renderFrame(fitter, atlas, programs, camera, shadowfit::fitToSceneBounds(sun, bounds, options.sun.shadowResolution), {clipFromWorld, eye, bounds},
              lamps, ids, draw);

  writePpm(out + "/engine_example.ppm");
  writeLayers(out + "/layers.json", shadowfit::probe::readLayers(fitter));  // a tool's read-back, not the frame loop's
  std::printf("engine_example: %s with %d layer(s) of %d^2, layer 0 crop scale (%.3f, %.3f); %s for %zu lamps; wrote "
              "%s/engine_example.ppm and %s/layers.json\n",
              shadowfit::toString(options.sun.technique), fitter.layerCount(), options.sun.shadowResolution,
              shadowfit::probe::readCrop(fitter, 0).scale.x, shadowfit::probe::readCrop(fitter, 0).scale.y,
              shadowfit::toString(options.lamps.rule), lamps.size(), out.c_str(), out.c_str());
  const bool lampsSeen = checkLamps(camera.depth, camera.lampBits, clipFromWorld, lamps);
  return glGetError() == GL_NO_ERROR && lampsSeen ? 0 : 1;
} catch (const std::exception& e) {
  std::fprintf(stderr, "engine_example: error: %s\n", e.what());
  return 1;
}
