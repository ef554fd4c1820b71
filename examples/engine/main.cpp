// A small engine that adopts shadowfit::core: its own headless context, its own procedural scene
// (a box over a ground plane, the testbed's "box" scene), its own shaders (each with one
// `#include "shadowfit/..."`, resolved by the fitter's preprocess()), and the frame loop of the
// docs/guide/engine.md: four fitter calls. Writes the image (PPM) and, as a tool would, the
// fitted layers read back (JSON, the schema of `shadowfit render`'s layers.json).
//   engine_example [--technique fit-visible|fit-shadowed] [--partitions K] [--filter NAME] [--out DIR]
#include <shadowfit/light_fitter.hpp>
#include <shadowfit/light_fitter_probe.hpp>

#include <epoxy/egl.h>  // libepoxy, the loader the core links, resolves EGL and GL alike
#include <epoxy/gl.h>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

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

constexpr int kWidth = 320, kHeight = 180, kResolution = 512;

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

GLuint buildProgram(const shadowfit::LightFitter& fitter, const std::string& vertex, const std::string& fragment) {
  const GLuint program = glCreateProgram();
  for (auto [type, name] : {std::pair{GL_VERTEX_SHADER, vertex}, {GL_FRAGMENT_SHADER, fragment}}) {
    const std::string text = fitter.preprocess(readFile(std::string(EXAMPLE_SHADER_DIR) + "/" + name));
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

// --technique fit-visible|fit-shadowed, --partitions K, --filter NAME, --out DIR over the library's
// defaults (fit-shadowed, pcf3).
shadowfit::LightFitSettings parseOptions(int argc, char** argv, std::string& out) {
  shadowfit::LightFitSettings settings;  // the library's defaults, but for what the options say
  settings.technique = shadowfit::FitTechnique::ShadowedPixels;
  settings.shadowResolution = kResolution;
  settings.filter = *shadowfit::ShadowFilter::parse("pcf3");
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string option = argv[i], value = argv[i + 1];
    if (option == "--technique" && (value == "fit-visible" || value == "fit-shadowed"))
      settings.technique = value == "fit-visible" ? shadowfit::FitTechnique::VisiblePixels : shadowfit::FitTechnique::ShadowedPixels;
    else if (option == "--partitions") settings.partitions = std::stoi(value);
    else if (option == "--filter" && shadowfit::ShadowFilter::parse(value)) settings.filter = *shadowfit::ShadowFilter::parse(value);
    else if (option == "--out") out = value;
    else throw std::invalid_argument("unknown option " + option + " " + value);
  }
  return settings;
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

// The camera's depth (the pre-pass writes it, fit() reads it, shading tests against it) and colour.
struct CameraTargets {
  GLuint depth = 0, color = 0, depthFramebuffer = 0, colorFramebuffer = 0;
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
  return t;
}

}  // namespace

int main(int argc, char** argv) try {
  std::string out = ".";
  const shadowfit::LightFitSettings settings = parseOptions(argc, argv, out);
  makeContext();
  glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE);  // the library's clip-space convention

  // Scene, camera and sun. The camera's far plane reaches the farthest corner of the scene.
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

  uploadScene(scene);
  const auto draw = [&] { glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(scene.size())); };

  // The library: one fitter, which owns the shadow-map set, S' and the lookup's samplers; the
  // engine owns its programs and the camera targets.
  shadowfit::LightFitter fitter(settings);
  const GLuint depthProgram = buildProgram(fitter, "depth.vert", "depth.frag");
  const GLuint casterProgram = buildProgram(fitter, "caster.vert", "caster.frag");
  const GLuint shadeProgram = buildProgram(fitter, "shade.vert", "shade.frag");
  const CameraTargets camera = makeCameraTargets();
  const auto drawCasters = [&](int layer) {
    glUseProgram(casterProgram);
    glProgramUniform1i(casterProgram, 1, layer);
    draw();
  };

  // ---- one frame, as an engine runs it every frame: four fitter calls ----
  // 1. The scene fit of the light and the camera.
  fitter.beginFrame(shadowfit::fitToSceneBounds(sun, bounds, kResolution), clipFromWorld);
  // 2. S' (fit-shadowed only; no passes otherwise): the casters from the scene fit, coarser.
  for (const shadowfit::CasterPass& pass : fitter.casterPasses(shadowfit::CasterStage::Coarse)) {
    pass.bind();
    drawCasters(pass.layer);
  }
  // 3. The camera's depth, then the reduction and the crop on the GPU (nothing read back).
  glBindFramebuffer(GL_FRAMEBUFFER, camera.depthFramebuffer);
  glViewport(0, 0, kWidth, kHeight);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glClear(GL_DEPTH_BUFFER_BIT);
  glUseProgram(depthProgram);
  glProgramUniformMatrix4fv(depthProgram, 0, 1, GL_FALSE, glm::value_ptr(clipFromWorld));
  draw();
  fitter.fit(camera.depth, kWidth, kHeight);
  // 4. The shadow pass: every layer of the set through its crop.
  for (const shadowfit::CasterPass& pass : fitter.casterPasses(shadowfit::CasterStage::Shadow)) {
    pass.bind();
    drawCasters(pass.layer);
  }
  glDisable(GL_DEPTH_CLAMP);
  // 5. Shading: the lookup's state bound, shadowfitVisibility() in the fragment shader.
  glBindFramebuffer(GL_FRAMEBUFFER, camera.colorFramebuffer);
  glViewport(0, 0, kWidth, kHeight);
  const float sky[4] = {0.5f, 0.62f, 0.8f, 1.0f};
  glClearBufferfv(GL_COLOR, 0, sky);
  glDepthFunc(GL_LEQUAL);
  fitter.bindLookup();
  glUseProgram(shadeProgram);
  glProgramUniformMatrix4fv(shadeProgram, 0, 1, GL_FALSE, glm::value_ptr(clipFromWorld));
  glProgramUniform3fv(shadeProgram, 2, 1, glm::value_ptr(-sun.wsDirection));
  draw();

  writePpm(out + "/engine_example.ppm");
  writeLayers(out + "/layers.json", shadowfit::probe::readLayers(fitter));  // a tool's read-back, not the frame loop's
  std::printf("engine_example: %s with %d layer(s) of %d^2, layer 0 crop scale (%.3f, %.3f); wrote %s/engine_example.ppm "
              "and %s/layers.json\n",
              shadowfit::toString(settings.technique), fitter.layerCount(), kResolution, shadowfit::probe::readCrop(fitter, 0).scale.x,
              shadowfit::probe::readCrop(fitter, 0).scale.y, out.c_str(), out.c_str());
  return glGetError() == GL_NO_ERROR ? 0 : 1;
} catch (const std::exception& e) {
  std::fprintf(stderr, "engine_example: error: %s\n", e.what());
  return 1;
}
