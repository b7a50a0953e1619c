#include "render_node/renderer.h"

#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#include <png.h>

#include <cerrno>
#include <cmath>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <unordered_map>

#include "physics/object_model.h"

namespace dsim::render {
namespace {

constexpr double kPi = 3.14159265358979323846;

bool Finite(const Eigen::Vector3d& v) { return v.allFinite(); }

Eigen::Matrix4d LookAt(const Camera& c) {
  const Eigen::Vector3d f = (c.target - c.eye).normalized();
  const Eigen::Vector3d s = f.cross(c.up).normalized();
  const Eigen::Vector3d u = s.cross(f);
  Eigen::Matrix4d v = Eigen::Matrix4d::Identity();
  v.block<1, 3>(0, 0) = s.transpose();
  v.block<1, 3>(1, 0) = u.transpose();
  v.block<1, 3>(2, 0) = -f.transpose();
  v(0, 3) = -s.dot(c.eye);
  v(1, 3) = -u.dot(c.eye);
  v(2, 3) = f.dot(c.eye);
  return v;
}

Eigen::Matrix4d Projection(const Camera& c, double aspect) {
  Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
  const double n = c.near_m, f = c.far_m;
  if (c.ortho_height_m > 0) {
    const double h = c.ortho_height_m / 2, w = h * aspect;
    p(0, 0) = 1 / w;
    p(1, 1) = 1 / h;
    p(2, 2) = -2 / (f - n);
    p(2, 3) = -(f + n) / (f - n);
    p(3, 3) = 1;
  } else {
    const double t = 1.0 / std::tan(c.fov_y_deg * kPi / 360.0);
    p(0, 0) = t / aspect;
    p(1, 1) = t;
    p(2, 2) = (f + n) / (n - f);
    p(2, 3) = 2 * f * n / (n - f);
    p(3, 2) = -1;
  }
  return p;
}

// The world size of one pixel (m) at point p_W: the view height at p's depth over the image
// height (orthographic: the view height over the image height).
double PixelSizeAt(const Camera& c, int height_px, const Eigen::Vector3d& p_W) {
  if (c.ortho_height_m > 0) return c.ortho_height_m / height_px;
  const double depth = std::max(c.near_m, (p_W - c.eye).dot((c.target - c.eye).normalized()));
  return 2 * depth * std::tan(c.fov_y_deg * kPi / 360.0) / height_px;
}

// Area-weighted vertex normals of a deformed mesh, oriented like the rest normals.
void DeformedNormals(const std::vector<Eigen::Vector3d>& rest_normals,
                     const std::vector<std::array<int, 3>>& triangles, const Eigen::Matrix3Xd& X,
                     Eigen::Matrix3Xd* N) {
  N->setZero(3, X.cols());
  for (const auto& t : triangles) {
    const Eigen::Vector3d n = (X.col(t[1]) - X.col(t[0])).cross(X.col(t[2]) - X.col(t[0]));
    for (int k : t) N->col(k) += n;
  }
  for (int v = 0; v < X.cols(); ++v) {
    double len = N->col(v).norm();
    if (len <= 0) {
      N->col(v) = rest_normals[v];
      continue;
    }
    if (N->col(v).dot(rest_normals[v]) < 0) len = -len;  // triangle winding is not assumed
    N->col(v) /= len;
  }
}

void Interleave(const Eigen::Matrix3Xd& X, const Eigen::Matrix3Xd& N, std::vector<float>* out) {
  out->resize(static_cast<size_t>(X.cols()) * 6);
  float* o = out->data();
  for (int v = 0; v < X.cols(); ++v) {
    for (int k = 0; k < 3; ++k) *o++ = static_cast<float>(X(k, v));
    for (int k = 0; k < 3; ++k) *o++ = static_cast<float>(N(k, v));
  }
}

Eigen::VectorXd ModesOf(const ObjectModel& model, const Eigen::VectorXd& modes) {
  if (modes.size() == model.mode_count()) return modes;
  if (modes.size() == 0) return Eigen::VectorXd::Zero(model.mode_count());
  throw RenderError("an object drawn with " + std::to_string(modes.size()) +
                    " modal amplitudes has " + std::to_string(model.mode_count()) + " modes");
}

}  // namespace

void ValidateCamera(const Camera& c) {
  if (!Finite(c.eye) || !Finite(c.target) || !Finite(c.up))
    throw RenderError("camera: eye, target and up must be finite");
  if ((c.target - c.eye).norm() < 1e-9)
    throw RenderError("camera: the eye is on the target; move one of them");
  if (c.up.norm() < 1e-9 ||
      (c.target - c.eye).normalized().cross(c.up.normalized()).norm() < 1e-6) {
    throw RenderError("camera: up must not be zero or along the view direction");
  }
  if (!(c.near_m > 0) || !(c.far_m > c.near_m) || !std::isfinite(c.far_m)) {
    throw RenderError("camera: clip planes need 0 < near < far");
  }
  if (c.ortho_height_m < 0 || !std::isfinite(c.ortho_height_m))
    throw RenderError("camera: ortho height must be >= 0");
  if (c.ortho_height_m == 0 && !(c.fov_y_deg > 0 && c.fov_y_deg < 179)) {
    throw RenderError("camera: the field of view must be in (0, 179) degrees, got " +
                      std::to_string(c.fov_y_deg));
  }
}

Camera Camera::Framing(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, double aspect) {
  Camera c;
  const Eigen::Vector3d center = (lo + hi) / 2;
  const double radius = std::max(0.05, (hi - lo).norm() / 2);
  const Eigen::Vector3d dir = (c.eye - c.target).normalized();
  const double half_fov = c.fov_y_deg * kPi / 360.0;
  const double fit = std::min(std::sin(half_fov), std::sin(std::atan(std::tan(half_fov) * aspect)));
  c.target = center;
  c.eye = center + dir * (1.1 * radius / fit);
  c.far_m = std::max(c.far_m, 4 * (c.eye - center).norm());
  return c;
}

Color PaletteColor(int k) {
  static const Color kColors[] = {
      {0.89f, 0.29f, 0.20f}, {0.20f, 0.51f, 0.81f}, {0.30f, 0.69f, 0.29f}, {0.60f, 0.31f, 0.64f},
      {1.00f, 0.50f, 0.00f}, {0.10f, 0.75f, 0.75f}, {0.90f, 0.45f, 0.70f}, {0.65f, 0.34f, 0.16f},
      {0.55f, 0.75f, 0.10f}, {0.35f, 0.35f, 0.80f},
  };
  const int n = static_cast<int>(sizeof(kColors) / sizeof(kColors[0]));
  return kColors[((k % n) + n) % n];
}

Eigen::Matrix4d DisplayMatrix(const ObjectModel& model, const Eigen::Vector3d& p_WB,
                              const Eigen::Quaterniond& q_WB, const Eigen::VectorXd& modes,
                              double* nonaffine_bound_m) {
  DeformationField field;
  model.ComputeField(ModesOf(model, modes), &field);
  const Eigen::Matrix3d R = q_WB.normalized().toRotationMatrix();
  Eigen::Matrix4d M = Eigen::Matrix4d::Identity();
  M.topLeftCorner<3, 3>() = R * (Eigen::Matrix3d::Identity() + field.affine);
  M.topRightCorner<3, 1>() = R * field.offset + p_WB;
  if (nonaffine_bound_m) *nonaffine_bound_m = field.zero ? 0.0 : field.nonaffine_bound;
  return M;
}

// ---- PNG ----------------------------------------------------------------------------------

namespace {
// libpng reports errors by longjmp: nothing here lives across the setjmp but libpng's own.
bool EncodePng(FILE* file, int width, int height, png_bytep* rows) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  if (!png) return false;
  png_infop info = png_create_info_struct(png);
  if (!info || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, info ? &info : nullptr);
    return false;
  }
  png_init_io(png, file);
  // Fast compression: a frame of a live run must be written within its frame time (level 1
  // with the Sub filter is several times faster than the default, for files about 1.4x larger).
  png_set_compression_level(png, 1);
  png_set_filter(png, 0, PNG_FILTER_SUB);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8,
               PNG_COLOR_TYPE_RGBA, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  png_write_image(png, rows);
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}
}  // namespace

void WritePng(const Image& image, const std::string& path) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgba.size() != static_cast<size_t>(image.width) * image.height * 4) {
    throw RenderError("cannot write " + path +
                      ": the image is empty or its buffer has the wrong size");
  }
  // Written beside the target and renamed, so that a reader never sees half a frame.
  const std::string tmp = path + ".part";
  FILE* file = std::fopen(tmp.c_str(), "wb");
  if (!file) throw RenderError("cannot write " + path + ": " + std::strerror(errno));
  std::vector<png_bytep> rows(static_cast<size_t>(image.height));
  for (int y = 0; y < image.height; ++y) {
    rows[static_cast<size_t>(y)] =
        const_cast<png_bytep>(image.rgba.data() + static_cast<size_t>(y) * image.width * 4);
  }
  const bool ok = EncodePng(file, image.width, image.height, rows.data());
  const bool closed = std::fclose(file) == 0;
  if (!ok || !closed) {
    std::remove(tmp.c_str());
    throw RenderError("cannot write " + path +
                      (ok ? ": " + std::string(std::strerror(errno)) : ": libpng failed"));
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw RenderError("cannot write " + path + " (rename failed)");
  }
}

Image ReadPng(const std::string& path) {
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&png, path.c_str())) {
    throw RenderError("cannot read " + path + ": " + png.message);
  }
  png.format = PNG_FORMAT_RGBA;
  Image image;
  image.width = static_cast<int>(png.width);
  image.height = static_cast<int>(png.height);
  image.rgba.resize(PNG_IMAGE_SIZE(png));
  if (!png_image_finish_read(&png, nullptr, image.rgba.data(), 0, nullptr)) {
    png_image_free(&png);
    throw RenderError("cannot read " + path + ": " + png.message);
  }
  return image;
}

// ---- the renderer ---------------------------------------------------------------------------

struct Renderer::Impl {
  struct Mesh {
    std::shared_ptr<const ObjectModel> model;  // keeps the key alive
    GLuint vbo = 0, ibo = 0;
    GLsizei indices = 0;
  };
  OSMesaContext ctx = nullptr;
  std::vector<uint8_t> buffer;
  int width = 0, height = 0;
  std::unordered_map<const ObjectModel*, Mesh> meshes;
  GLuint floor_list = 0;
  std::vector<float> scratch;
  Eigen::Matrix3Xd X, N;

  void MakeCurrent() {
    if (!OSMesaMakeCurrent(ctx, buffer.data(), GL_UNSIGNED_BYTE, width, height)) {
      throw RenderError("OSMesa could not make its context current");
    }
    OSMesaPixelStore(OSMESA_Y_UP, 0);
  }

  const Mesh& MeshOf(const std::shared_ptr<const ObjectModel>& model, RenderStats* stats) {
    auto it = meshes.find(model.get());
    if (it != meshes.end()) return it->second;
    const SurfaceMesh& m = model->mesh();
    Mesh g;
    g.model = model;
    Eigen::Matrix3Xd Xr(3, m.vertices.size()), Nr(3, m.vertices.size());
    for (size_t v = 0; v < m.vertices.size(); ++v) {
      Xr.col(static_cast<Eigen::Index>(v)) = m.vertices[v];
      Nr.col(static_cast<Eigen::Index>(v)) = m.normals[v];
    }
    Interleave(Xr, Nr, &scratch);
    std::vector<GLuint> idx;
    idx.reserve(m.triangles.size() * 3);
    for (const auto& t : m.triangles) {
      for (int k : t) idx.push_back(static_cast<GLuint>(k));
    }
    glGenBuffers(1, &g.vbo);
    glBindBuffer(GL_ARRAY_BUFFER, g.vbo);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(scratch.size() * sizeof(float)),
                 scratch.data(), GL_STATIC_DRAW);
    glGenBuffers(1, &g.ibo);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.ibo);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(idx.size() * sizeof(GLuint)),
                 idx.data(), GL_STATIC_DRAW);
    g.indices = static_cast<GLsizei>(idx.size());
    ++stats->meshes_uploaded;
    return meshes.emplace(model.get(), std::move(g)).first->second;
  }

  void DrawArrays(GLuint vbo, const Mesh& mesh) {
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    glVertexPointer(3, GL_FLOAT, 6 * sizeof(float), reinterpret_cast<const void*>(0));
    glNormalPointer(GL_FLOAT, 6 * sizeof(float), reinterpret_cast<const void*>(3 * sizeof(float)));
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, mesh.ibo);
    glDrawElements(GL_TRIANGLES, mesh.indices, GL_UNSIGNED_INT, reinterpret_cast<const void*>(0));
  }

  // Draws X, N (interleaved) with the mesh's indices from client memory, which GL copies during
  // the draw. (Re-specifying one buffer object per object was half as fast on llvmpipe
  // whenever static and per-vertex objects were mixed in a frame.)
  void DrawDynamic(const Mesh& mesh, RenderStats* stats) {
    Interleave(X, N, &scratch);
    glBindBuffer(GL_ARRAY_BUFFER, 0);  // client arrays: GL copies them during the draw
    glVertexPointer(3, GL_FLOAT, 6 * sizeof(float), scratch.data());
    glNormalPointer(GL_FLOAT, 6 * sizeof(float), scratch.data() + 3);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, mesh.ibo);
    glDrawElements(GL_TRIANGLES, mesh.indices, GL_UNSIGNED_INT, reinterpret_cast<const void*>(0));
    stats->vertices_uploaded += X.cols();
  }

  void BuildFloor(const RenderOptions& o) {
    floor_list = glGenLists(1);
    glNewList(floor_list, GL_COMPILE);
    const double tile = 0.5, e = o.floor_half_extent_m, z = o.floor_height_m;
    const int n = static_cast<int>(std::ceil(e / tile));
    glBegin(GL_QUADS);
    glNormal3d(0, 0, 1);
    for (int i = -n; i < n; ++i) {
      for (int j = -n; j < n; ++j) {
        if ((i + j) & 1) {
          glColor3f(0.42f, 0.42f, 0.40f);
        } else {
          glColor3f(0.58f, 0.58f, 0.55f);
        }
        glVertex3d(i * tile, j * tile, z);
        glVertex3d((i + 1) * tile, j * tile, z);
        glVertex3d((i + 1) * tile, (j + 1) * tile, z);
        glVertex3d(i * tile, (j + 1) * tile, z);
      }
    }
    glEnd();
    glEndList();
  }
};

Renderer::Renderer(const RenderOptions& options)
    : options_(options), impl_(std::make_unique<Impl>()) {
  if (options.width < 1 || options.width > 8192 || options.height < 1 || options.height > 8192) {
    throw RenderError("image size " + std::to_string(options.width) + "x" +
                      std::to_string(options.height) +
                      " is out of range; width and height must be in 1..8192");
  }
  if (!(options.floor_half_extent_m > 0) || !std::isfinite(options.floor_height_m)) {
    throw RenderError("the floor needs a finite height and a positive extent");
  }
  ValidateCamera(options.camera);
  Impl& g = *impl_;
  g.width = options.width;
  g.height = options.height;
  g.buffer.assign(static_cast<size_t>(g.width) * g.height * 4, 0);
  g.ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
  if (!g.ctx)
    throw RenderError("OSMesa could not create a context (is Debian's libosmesa6 installed?)");
  g.MakeCurrent();
  glViewport(0, 0, g.width, g.height);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_NORMALIZE);  // scaled and sheared display matrices
  glEnable(GL_COLOR_MATERIAL);
  glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
  glShadeModel(GL_SMOOTH);
  const GLfloat ambient[] = {0.30f, 0.30f, 0.30f, 1.0f};
  const GLfloat diffuse[] = {0.75f, 0.75f, 0.75f, 1.0f};
  const GLfloat none[] = {0.0f, 0.0f, 0.0f, 1.0f};
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
  glLightfv(GL_LIGHT0, GL_AMBIENT, none);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, diffuse);
  glLightfv(GL_LIGHT0, GL_SPECULAR, none);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_NORMAL_ARRAY);
  g.BuildFloor(options);
  if (glGetError() != GL_NO_ERROR) throw RenderError("OpenGL set-up failed in the OSMesa context");
}

Renderer::~Renderer() {
  if (impl_ && impl_->ctx) OSMesaDestroyContext(impl_->ctx);
}

void Renderer::SetCamera(const Camera& camera) {
  ValidateCamera(camera);
  options_.camera = camera;
}

void Renderer::Render(const Frame& frame) {
  Impl& g = *impl_;
  g.MakeCurrent();
  stats_.vertices_uploaded = 0;
  stats_.per_vertex_objects = 0;
  glClearColor(kSkyRgb[0] / 255.0f, kSkyRgb[1] / 255.0f, kSkyRgb[2] / 255.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  const Eigen::Matrix4d P = Projection(options_.camera, static_cast<double>(g.width) / g.height);
  glLoadMatrixd(P.data());
  glMatrixMode(GL_MODELVIEW);
  const Eigen::Matrix4d V = LookAt(options_.camera);
  glLoadMatrixd(V.data());
  const GLfloat light_dir[] = {0.35f, -0.55f, 1.0f, 0.0f};  // W, towards the light
  glLightfv(GL_LIGHT0, GL_POSITION, light_dir);
  if (options_.floor) glCallList(g.floor_list);

  for (const DrawObject& o : frame.objects) {
    if (!o.model) throw RenderError("an object to draw has no model");
    if (!Finite(o.p_WB) || !o.q_WB.coeffs().allFinite() || !o.modes.allFinite())
      continue;  // never drawn
    const ObjectModel& model = *o.model;
    const Impl::Mesh& mesh = g.MeshOf(o.model, &stats_);
    const Eigen::VectorXd q = ModesOf(model, o.modes);
    glColor3f(o.color.r, o.color.g, o.color.b);
    const Eigen::Matrix3d R = o.q_WB.normalized().toRotationMatrix();
    if (options_.reupload_every_vertex) {
      // Every vertex to world coordinates on the CPU, uploaded each frame.
      g.X = model.rest_vertices();
      if (q.size())
        g.X += Eigen::Map<const Eigen::Matrix3Xd>((model.vertex_modes() * q).eval().data(), 3,
                                                  g.X.cols());
      g.X = (R * g.X).colwise() + o.p_WB;
      const SurfaceMesh& m = model.mesh();
      g.N.resize(3, g.X.cols());
      for (int v = 0; v < g.X.cols(); ++v) g.N.col(v) = R * m.normals[v];
      glPushMatrix();
      g.DrawDynamic(mesh, &stats_);
      glPopMatrix();
      ++stats_.per_vertex_objects;
      continue;
    }
    double nonaffine = 0;
    const Eigen::Matrix4d M = DisplayMatrix(model, o.p_WB, o.q_WB, q, &nonaffine);
    const bool per_vertex = options_.path == DeformPath::kPerVertex ||
                            (options_.path == DeformPath::kAuto &&
                             nonaffine > options_.nonaffine_tolerance_px *
                                             PixelSizeAt(options_.camera, g.height, o.p_WB));
    glPushMatrix();
    if (per_vertex) {
      Eigen::Matrix4d rigid = Eigen::Matrix4d::Identity();
      rigid.topLeftCorner<3, 3>() = R;
      rigid.topRightCorner<3, 1>() = o.p_WB;
      glMultMatrixd(rigid.data());
      g.X = model.rest_vertices();
      if (q.size())
        g.X += Eigen::Map<const Eigen::Matrix3Xd>((model.vertex_modes() * q).eval().data(), 3,
                                                  g.X.cols());
      DeformedNormals(model.mesh().normals, model.mesh().triangles, g.X, &g.N);
      g.DrawDynamic(mesh, &stats_);
      ++stats_.per_vertex_objects;
    } else {
      glMultMatrixd(M.data());
      g.DrawArrays(mesh.vbo, mesh);
    }
    glPopMatrix();
  }

  for (const Marker& m : frame.markers) {
    if (!Finite(m.p_W) || !m.q_W.coeffs().allFinite() || !(m.size_m > 0)) continue;
    Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
    if (m.has_orientation) T.topLeftCorner<3, 3>() = m.q_W.normalized().toRotationMatrix();
    T.topRightCorner<3, 1>() = m.p_W;
    const double hx = m.has_orientation ? m.size_m : m.size_m / 2,
                 hy = m.has_orientation ? m.size_m / 5 : m.size_m / 2;
    glPushMatrix();
    glMultMatrixd(T.data());
    glColor3f(m.color.r, m.color.g, m.color.b);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glBegin(GL_QUADS);
    for (int axis = 0; axis < 3; ++axis) {
      for (int sign = -1; sign <= 1; sign += 2) {
        Eigen::Vector3d n = Eigen::Vector3d::Zero();
        n[axis] = sign;
        const int a = (axis + 1) % 3, b = (axis + 2) % 3;
        const Eigen::Vector3d h(hx, hy, hy);
        glNormal3d(n.x(), n.y(), n.z());
        const double corners[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
        for (int c = 0; c < 4; ++c) {
          const int k = sign > 0 ? c : 3 - c;
          Eigen::Vector3d p = Eigen::Vector3d::Zero();
          p[axis] = sign * h[axis];
          p[a] = corners[k][0] * h[a];
          p[b] = corners[k][1] * h[b];
          glVertex3d(p.x(), p.y(), p.z());
        }
      }
    }
    glEnd();
    glPopMatrix();
  }
  glFinish();
  if (glGetError() != GL_NO_ERROR)
    throw RenderError("OpenGL reported an error while drawing a frame");
}

Image Renderer::Capture() const {
  Image image;
  image.width = impl_->width;
  image.height = impl_->height;
  image.rgba = impl_->buffer;
  return image;
}

}  // namespace dsim::render
