#pragma once
// The immutable model of one object (MuJoCo's mjModel to ObjectState's mjData): shape,
// material, rigid-body inertia, surface mesh and modal basis, all derived once from an
// ObjectDescription (what the ObjectSpec topic carries), identically on every node.
//
// Deformation (thesis eqs. 2.9-2.10): a body-frame material point r of the undeformed
// object moves to p = r + u(r), u(r) = sum_n N_n(r / h) U_n, where U (27 x 3) are the
// nodal displacements U = sum_k q_k phi_k of the kept deformation modes of a 27-node element
// fitted to the object's bounding box (half extents h). The world position is
// X = R_WB p + p_WB. The six rigid modes are not kept: rigid motion is (R_WB, p_WB).
#include <Eigen/Core>
#include <memory>
#include <vector>

#include "physics/modal_basis.h"
#include "physics/superquadric.h"

namespace dsim {

struct MaterialProperties {
  double density = 1000.0;        // kg/m^3
  double youngs_modulus = 2.0e5;  // Pa
  double poisson_ratio = 0.3;     // [0, 0.5)
  double rayleigh_alpha = 0.0;    // 1/s  (C = alpha M + beta K)
  double rayleigh_beta = 0.01;    // s
};

struct ObjectDescription {
  int id = 0;  // >= 1
  SuperquadricShape shape;
  MaterialProperties material;
  int modes = 12;  // deformation modes kept, 0..kMaxModes
  int mesh_vertices = 182;
  int spike_count = 0;
  double spike_height = 0.0;  // m
  bool fixed = false;

  static constexpr int kMaxModes = 75;  // 81 dofs of one element - 6 rigid modes
};

// A group of nearby surface samples with its rest bounding sphere (B frame), the leaf level of
// the per-object sample hierarchy used to reject whole groups in the narrowphase.
struct VertexCluster {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();  // m
  double radius = 0;                                 // m
  std::vector<int> vertices;
};

// Per-object nodal field of the current modal amplitudes, with the affine part of the
// deformation (least-squares u ~ A r + c over the element, the scale/shear of eq. 2.12 that
// a 4x4 display matrix can draw) and a bound on the rest.
struct DeformationField {
  Eigen::Matrix<double, 27, 3> nodal = Eigen::Matrix<double, 27, 3>::Zero();  // m
  // The same by node, padded: column n is (u_x, u_y, u_z, 0), so that the three components
  // are interpolated together (one pair of SIMD lanes per two components).
  Eigen::Matrix<double, 4, 27> nodal_by_node = Eigen::Matrix<double, 4, 27>::Zero();  // m
  Eigen::Matrix3d affine = Eigen::Matrix3d::Zero();              // A (dimensionless)
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();              // c (m)
  Eigen::Matrix3d affine_inverse = Eigen::Matrix3d::Identity();  // (I + A)^-1
  double nonaffine_bound = 0.0;     // max |u(r) - A r - c| over the element (m), an upper bound
  double displacement_bound = 0.0;  // max |u(r)| over the element (m), an upper bound
  bool zero = true;                 // all amplitudes are 0
};

// A model depends only on the description without its id, so bodies with equal
// descriptions may share one.
class ObjectModel {
 public:
  // Throws std::invalid_argument for an invalid description (message names the field).
  explicit ObjectModel(const ObjectDescription& description);

  const ObjectDescription& description() const { return description_; }
  bool fixed() const { return description_.fixed; }
  const SuperquadricShape& shape() const { return description_.shape; }

  double mass() const { return mass_; }                                  // kg
  const Eigen::Vector3d& principal_inertia() const { return inertia_; }  // kg m^2, body axes
  // The sampled surface, its vertices numbered cluster by cluster (see clusters()).
  const SurfaceMesh& mesh() const { return mesh_; }
  int vertex_count() const { return static_cast<int>(mesh_.vertices.size()); }
  // Rest vertices, 3 x V (m, body frame).
  const Eigen::Matrix3Xd& rest_vertices() const { return rest_vertices_; }
  const Eigen::Vector3d& element_half_extents() const { return half_extents_; }
  double bounding_radius() const { return bounding_radius_; }  // max |rest vertex| (m)
  // Radius of a ball about the centre that contains the undeformed superquadric solid (the
  // region where the inside-outside function is < 1), spikes excluded (m).
  double implicit_radius() const { return implicit_radius_; }
  // Mean distance between neighbouring surface samples (m): sqrt(area / vertices).
  double sample_spacing() const { return sample_spacing_; }

  // Clusters of at most kMaxClusterSize vertices by recursive median split.
  const std::vector<VertexCluster>& clusters() const { return clusters_; }
  static constexpr int kMaxClusterSize = 16;

  int mode_count() const { return static_cast<int>(omega_.size()); }
  const Eigen::VectorXd& omega() const { return omega_; }            // rad/s, ascending
  const Eigen::VectorXd& modal_damping() const { return damping_; }  // alpha + beta omega^2 (1/s)
  const ModalBasis& basis() const { return basis_; }                 // all 81 modes
  const Eigen::MatrixXd& node_modes() const { return node_modes_; }  // 81 x m kept modes
  // Displacement of every rest vertex per unit amplitude: 3V x m (row 3 v + axis).
  const Eigen::MatrixXd& vertex_modes() const { return vertex_modes_; }
  // The same two by axis (all x, then all y, then all z), for loops over all vertices that
  // handle one axis per SIMD lane: V x 3 rest vertices, 3V x m modes (row v + V axis).
  const Eigen::Matrix<double, Eigen::Dynamic, 3>& rest_vertices_by_axis() const {
    return rest_vertices_by_axis_;
  }
  const Eigen::MatrixXd& vertex_modes_by_axis() const { return vertex_modes_by_axis_; }

  // u(r) = W(r) q: W is 3 x m (1/sqrt(kg)), the modal load projection of a force f applied
  // at material point r is W(r)^T f.
  void ModeMatrixAt(const Eigen::Vector3d& r, Eigen::Matrix3Xd* W) const;

  // Inverse effective mass (1/kg) of material point r for the worst force direction: the
  // largest eigenvalue of I/m + [r]x^T diag(1/I) [r]x + W(r) W(r)^T (translation, rotation,
  // deformation), invariant under the body's rotation.
  // Explicit penalty and constraint springs are stable while k dt^2 * this stays small.
  double PointInverseMass(const Eigen::Vector3d& r) const;

  // The largest PointInverseMass over the surface samples (1/kg).
  double surface_inverse_mass() const { return surface_inverse_mass_; }

  // The nodal field and affine part for amplitudes q (size mode_count()).
  void ComputeField(const Eigen::VectorXd& q, DeformationField* field) const;

  // An upper bound of ComputeField(q)'s displacement_bound without the field: 1.953125 x
  // sum_k |q_k| max_n |phi_k at node n| (m modes' products instead of the field's 81 m).
  double DisplacementBound(const Eigen::VectorXd& q) const;

  // u(r) and, if wanted, du/dr for a field.
  Eigen::Vector3d Displacement(const DeformationField& field, const Eigen::Vector3d& r,
                               Eigen::Matrix3d* jacobian = nullptr) const;

  // Interpolates any nodal field (27 x 3, e.g. nodal velocities) at material point r:
  // sum_n N_n(r / h) values_n, and can scatter a point value back: nodal_n += N_n(r / h) f
  // (the consistent nodal load of a force f at r).
  Eigen::Vector3d Interpolate(const Eigen::Matrix<double, 27, 3>& values,
                              const Eigen::Vector3d& r) const;
  void Scatter(const Eigen::Vector3d& r, const Eigen::Vector3d& f,
               Eigen::Matrix<double, 27, 3>* nodal) const;
  // The same at rest vertex v, with the shape functions tabulated once per model.
  Eigen::Vector3d InterpolateAtVertex(const Eigen::Matrix<double, 27, 3>& values, int v) const {
    return values.transpose() * vertex_shape_.col(v);
  }
  void ScatterAtVertex(int v, const Eigen::Vector3d& f, Eigen::Matrix<double, 27, 3>* nodal) const {
    nodal->noalias() += vertex_shape_.col(v) * f.transpose();
  }
  // Straight in modal coordinates at rest vertex v, with W_v = rows 3 v.. 3 v + 2 of
  // vertex_modes() (3m products instead of the 81 of a nodal scatter or interpolation):
  // the velocity W_v qdot of the vertex (body frame), and the modal load W_v^T f of a force f
  // (body frame) at it, added to *modal (size mode_count()).
  Eigen::Vector3d VertexModalVelocity(int v, const Eigen::VectorXd& mode_rates) const {
    const int m = mode_count();
    const double* w = vertex_modes_t_.data() + 3 * v * m;
    double x = 0, y = 0, z = 0;
    for (int k = 0; k < m; ++k) {
      x += w[k] * mode_rates[k];
      y += w[m + k] * mode_rates[k];
      z += w[2 * m + k] * mode_rates[k];
    }
    return {x, y, z};
  }
  void ScatterAtVertexModal(int v, const Eigen::Vector3d& f, Eigen::VectorXd* modal) const {
    const int m = mode_count();
    const double* w = vertex_modes_t_.data() + 3 * v * m;
    double* out = modal->data();
    for (int k = 0; k < m; ++k) out[k] += w[k] * f.x() + w[m + k] * f.y() + w[2 * m + k] * f.z();
  }

  // Solves r + u(r) = p for the material point r (body frame): the affine part in closed
  // form, then Newton iterations (eq. 2.11). Returns false when it does not converge to
  // kInverseTolerance in kMaxNewtonIterations; *r then holds the last iterate.
  bool InvertDeformation(const DeformationField& field, const Eigen::Vector3d& p,
                         Eigen::Vector3d* r, Eigen::Matrix3d* jacobian) const;

  static constexpr int kMaxNewtonIterations = 8;
  static constexpr double kInverseTolerance = 1e-10;  // residual, relative to the element size
  static constexpr double kQuadraticStep = 1e-5;      // Newton step accepted as converged

 private:
  ObjectDescription description_;
  double mass_ = 0;
  Eigen::Vector3d inertia_;
  SurfaceMesh mesh_;
  Eigen::Matrix3Xd rest_vertices_;
  Eigen::Vector3d half_extents_;
  Eigen::Matrix<double, 3, 27> node_positions_;  // element nodes, B frame (m)
  double bounding_radius_ = 0;
  double implicit_radius_ = 0;
  double sample_spacing_ = 0;
  ModalBasis basis_;
  Eigen::VectorXd omega_;
  Eigen::VectorXd damping_;
  Eigen::MatrixXd node_modes_;
  Eigen::MatrixXd vertex_modes_;
  Eigen::MatrixXd vertex_modes_t_;  // its transpose, m x 3V: W_v^T contiguous per vertex
  Eigen::Matrix<double, Eigen::Dynamic, 3> rest_vertices_by_axis_;
  Eigen::MatrixXd vertex_modes_by_axis_;
  Eigen::Matrix<double, 27, Eigen::Dynamic> vertex_shape_;  // N_n(r_v / h), column v
  std::vector<VertexCluster> clusters_;
  double surface_inverse_mass_ = 0;
  Eigen::MatrixXd mode_affine_;    // 9 x m, A_k column-major
  Eigen::MatrixXd mode_offset_;    // 3 x m
  Eigen::VectorXd mode_node_max_;  // per kept mode: max over the nodes of |phi_k at the node|
};

// Validates a description; throws std::invalid_argument naming the field.
void ValidateObjectDescription(const ObjectDescription& d);

}  // namespace dsim
