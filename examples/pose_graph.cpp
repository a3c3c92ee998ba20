// pose_graph: a loop of 100 poses with noisy odometry and one loop closure, solved by Ceres
// three times: with rtf's CeresManifold on Transform parameter blocks, its residual
// differentiated by autodiff and analytically by the typed chain rule (J_log_x, J_compose_x,
// J_inverse_x: each product checked by the compiler), and with Ceres' own
// EigenQuaternionManifold plus a translation block. The residual is the same function of the
// poses in all three (rtf's log of the relative pose error, a Twist of the node's frame), so
// they must reach the same optimum: the example polishes each answer by Gauss-Newton with the
// typed Jacobians and checks that the three agree to 1e-9 (they do to about 1e-13), that the
// analytic solve takes no more iterations than Ceres' own, and prints each one's time.
#include <ceres/ceres.h>
#include <Eigen/SparseCholesky>
#include <rtf/ceres.hpp>
#include <rtf/rtf.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <random>
#include <vector>

RTF_FRAME(World);
RTF_FRAME(Node);

namespace {

using Pose = rtf::Transform<World, Node>;
using Motion = rtf::Transform<Node, Node>;
constexpr std::size_t kNodes = 100;

// r = log(Z^-1 T_i^-1 T_j): the measured relative motion Z against the estimated one, a
// Twist<Node> (zero when they agree), for poses given as rtf values of any scalar.
template <class T>
Eigen::Matrix<T, 6, 1> relative_pose_error(const rtf::Transform<World, Node, T>& t_i,
                                           const rtf::Transform<World, Node, T>& t_j, const Motion& z) {
  const rtf::Transform<Node, Node, T> estimated = t_i.inverse() * t_j;
  // Whitened by the odometry's noise (0.02 m, 0.01 rad): each component in standard deviations.
  const Eigen::Matrix<T, 6, 1> weights(T(50), T(50), T(50), T(100), T(100), T(100));
  return rtf::log(z.inverse().cast<T>() * estimated).eigen().cwiseProduct(weights);
}

// The residual on rtf's 12-double blocks.
struct RtfEdge {
  Motion z;
  template <class T>
  bool operator()(const T* a, const T* b, T* residual) const {
    using P = rtf::Transform<World, Node, T>;
    Eigen::Map<Eigen::Matrix<T, 6, 1>> r(residual);
    r = relative_pose_error(rtf::from_ceres_block<P>(a), rtf::from_ceres_block<P>(b), z);
    return true;
  }
};

// The same residual with its Jacobians by the typed chain rule. For e = z^-1 (t_i^-1 t_j) and
// r = log(e), right perturbations of t_i and t_j (Twist<Node>): d r / d t_j = J_log(e)
// J_compose_y(z^-1, m) J_compose_y(t_i^-1, t_j), d r / d t_i the same through J_compose_x and
// J_inverse_x. Ceres asks for Jacobians in the 12 ambient coordinates; a tangent Jacobian J
// becomes J * MinusJacobian(x), which Ceres' PlusJacobian turns back into J.
// A measured relative motion from node i to node j.
struct Edge {
  std::size_t i, j;
  Motion z;
};

// The whitened residual and its tangent Jacobians (right perturbations of t_i and t_j, each a
// Twist<Node>), shared by the analytic cost function and the Gauss-Newton polish below.
struct EdgeLinearization {
  Eigen::Matrix<double, 6, 1> residual;
  rtf::Jacobian<rtf::Twist<Node>, rtf::Twist<Node>> J_r_ti, J_r_tj;
};

EdgeLinearization linearize(const Pose& t_i, const Pose& t_j, const Motion& z_inverse) {
  using Tangent = rtf::Twist<Node>;
  const rtf::Transform<Node, World> t_i_inverse = t_i.inverse();
  const Motion m = t_i_inverse * t_j;
  const Motion e = z_inverse * m;
  const rtf::Jacobian<Tangent, Tangent> weights(
      Eigen::Matrix<double, 6, 6>(Eigen::Matrix<double, 6, 1>(50, 50, 50, 100, 100, 100).asDiagonal()));
  const rtf::Jacobian<Tangent, Tangent> J_r_m = weights * rtf::J_log_x(e) * rtf::J_compose_y(z_inverse, m);
  return {weights.matrix() * rtf::log(e).eigen(), J_r_m * rtf::J_compose_x(t_i_inverse, t_j) * rtf::J_inverse_x(t_i),
          J_r_m * rtf::J_compose_y(t_i_inverse, t_j)};
}

class RtfAnalyticEdge final : public ceres::SizedCostFunction<6, 12, 12> {
 public:
  explicit RtfAnalyticEdge(const Motion& z) : z_inverse_(z.inverse()) {}

  bool Evaluate(double const* const* blocks, double* residual, double** jacobians) const override {
    const EdgeLinearization l =
        linearize(rtf::from_ceres_block<Pose>(blocks[0]), rtf::from_ceres_block<Pose>(blocks[1]), z_inverse_);
    Eigen::Map<Eigen::Matrix<double, 6, 1>> r(residual);
    r = l.residual;
    const auto to_ambient = [&](const rtf::Jacobian<rtf::Twist<Node>, rtf::Twist<Node>>& j, const double* block,
                                double* out) {
      Eigen::Matrix<double, 6, 12, Eigen::RowMajor> minus;
      manifold_.MinusJacobian(block, minus.data());
      Eigen::Map<Eigen::Matrix<double, 6, 12, Eigen::RowMajor>> ambient(out);
      ambient = j.matrix() * minus;
    };
    if (jacobians != nullptr && jacobians[0] != nullptr) to_ambient(l.J_r_ti, blocks[0], jacobians[0]);
    if (jacobians != nullptr && jacobians[1] != nullptr) to_ambient(l.J_r_tj, blocks[1], jacobians[1]);
    return true;
  }

 private:
  Motion z_inverse_;
  rtf::CeresManifold<Pose> manifold_;
};

// Gauss-Newton on the poses (node 0 fixed), with the same typed Jacobians: each step solves
// the normal equations for one Twist<Node> per pose and applies it on the right. It takes
// every step, which Levenberg-Marquardt cannot near the optimum, where the cost's rounding
// exceeds a step's decrease; so it refines the loop's softest deformation, which a gradient
// of 1e-10 leaves undetermined by 1e-8 m, down to the Jacobians' own rounding.
void polish(std::vector<Pose>& poses, const std::vector<Edge>& edges, int iterations) {
  const auto unknowns = static_cast<Eigen::Index>(6 * (poses.size() - 1));
  for (int iteration = 0; iteration < iterations; ++iteration) {
    std::vector<Eigen::Triplet<double>> entries;
    Eigen::VectorXd gradient = Eigen::VectorXd::Zero(unknowns);
    for (const Edge& e : edges) {
      const EdgeLinearization l = linearize(poses[e.i], poses[e.j], e.z.inverse());
      const std::size_t nodes[2] = {e.i, e.j};
      const Eigen::Matrix<double, 6, 6>* jacobians[2] = {&l.J_r_ti.matrix(), &l.J_r_tj.matrix()};
      for (int a = 0; a < 2; ++a) {
        if (nodes[a] == 0) continue;
        const auto row = static_cast<Eigen::Index>(6 * (nodes[a] - 1));
        gradient.segment<6>(row) += jacobians[a]->transpose() * l.residual;
        for (int b = 0; b < 2; ++b) {
          if (nodes[b] == 0) continue;
          const auto col = static_cast<Eigen::Index>(6 * (nodes[b] - 1));
          const Eigen::Matrix<double, 6, 6> block = jacobians[a]->transpose() * *jacobians[b];
          for (Eigen::Index r = 0; r < 6; ++r) {
            for (Eigen::Index c = 0; c < 6; ++c) entries.emplace_back(row + r, col + c, block(r, c));
          }
        }
      }
    }
    Eigen::SparseMatrix<double> normal(unknowns, unknowns);
    normal.setFromTriplets(entries.begin(), entries.end());
    const Eigen::VectorXd step = Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>>(normal).solve(-gradient);
    for (std::size_t k = 1; k < poses.size(); ++k) {
      const Eigen::Matrix<double, 6, 1> delta = step.segment<6>(static_cast<Eigen::Index>(6 * (k - 1)));
      poses[k] = rtf::rplus(poses[k], rtf::Twist<Node>(delta));
    }
  }
}

// The same residual on Ceres' quaternion (x, y, z, w) and translation blocks.
struct QuaternionEdge {
  Motion z;
  template <class T>
  static rtf::Transform<World, Node, T> pose(const T* q, const T* t) {
    const Eigen::Quaternion<T> rotation(q[3], q[0], q[1], q[2]);
    return rtf::Transform<World, Node, T>(
        rtf::Rotation<World, Node, T>::from_matrix_unchecked(rotation.toRotationMatrix()),
        rtf::Vector<World, T>(Eigen::Matrix<T, 3, 1>(t[0], t[1], t[2])));
  }
  template <class T>
  bool operator()(const T* qa, const T* ta, const T* qb, const T* tb, T* residual) const {
    Eigen::Map<Eigen::Matrix<T, 6, 1>> r(residual);
    r = relative_pose_error(pose(qa, ta), pose(qb, tb), z);
    return true;
  }
};

// The solve that is timed and counted: Levenberg-Marquardt to a gradient of 1e-10, with
// non-monotonic steps, since near the optimum the cost's rounding (about 1e-14 here) is larger
// than a step's decrease and a strictly monotonic search stalls on it.
ceres::Solver::Options solver_options() {
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  options.max_num_iterations = 100;
  options.function_tolerance = 1e-20;
  options.gradient_tolerance = 1e-10;
  options.parameter_tolerance = 1e-20;
  options.use_nonmonotonic_steps = true;
  options.num_threads = 1;
  return options;
}

}  // namespace

int main() {
  // The truth: nodes on a circle of radius 10 m, each facing along it, climbing slowly.
  std::vector<Pose> truth;
  for (std::size_t i = 0; i < kNodes; ++i) {
    const double a = 2 * std::acos(-1.0) * double(i) / double(kNodes);
    truth.emplace_back(rtf::Rotation<World, Node>::from_axis_angle(Eigen::Vector3d::UnitZ(), a + 1.5707963267948966),
                       rtf::Vector<World>(10 * std::cos(a), 10 * std::sin(a), 0.01 * double(i)));
  }
  // Odometry between neighbours, and the loop closure from the last node to the first, each
  // with noise of 0.01 rad and 0.02 m; the initial guess integrates the odometry.
  std::mt19937_64 rng(42);
  std::normal_distribution<double> rotation_noise(0.0, 0.01), translation_noise(0.0, 0.02);
  const auto noisy = [&](const Motion& m) {
    // One draw per statement: the order of a call's arguments is unspecified (g++ and clang++
    // differ), and the problem must be the same with every compiler.
    Eigen::Matrix<double, 6, 1> sample;
    for (int k = 0; k < 6; ++k) sample(k) = k < 3 ? translation_noise(rng) : rotation_noise(rng);
    const rtf::Twist<Node> e(sample);
    return Motion(m * rtf::exp(e));
  };
  std::vector<Edge> edges;
  for (std::size_t i = 0; i < kNodes; ++i) {
    const std::size_t j = (i + 1) % kNodes;
    edges.push_back({i, j, noisy(truth[i].inverse() * truth[j])});
  }
  std::vector<Pose> initial{truth[0]};
  for (std::size_t i = 0; i + 1 < kNodes; ++i) initial.push_back(initial.back() * edges[i].z.relabel<Node, Node>());

  // rtf: one 12-double block per pose, moved by CeresManifold (right perturbations, Twist<Node>).
  std::vector<std::array<double, 12>> blocks(kNodes);
  for (std::size_t i = 0; i < kNodes; ++i) rtf::to_ceres_block(initial[i], blocks[i].data());
  ceres::Problem::Options problem_options;
  problem_options.manifold_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  rtf::CeresManifold<Pose> manifold;
  ceres::Problem rtf_problem(problem_options);
  for (const Edge& e : edges) {
    rtf_problem.AddResidualBlock(new ceres::AutoDiffCostFunction<RtfEdge, 6, 12, 12>(new RtfEdge{e.z}), nullptr,
                                 blocks[e.i].data(), blocks[e.j].data());
  }
  for (auto& b : blocks) rtf_problem.SetManifold(b.data(), &manifold);
  rtf_problem.SetParameterBlockConstant(blocks[0].data());

  // rtf again, with the analytic Jacobians.
  std::vector<std::array<double, 12>> analytic_blocks(kNodes);
  for (std::size_t i = 0; i < kNodes; ++i) rtf::to_ceres_block(initial[i], analytic_blocks[i].data());
  ceres::Problem analytic_problem(problem_options);
  for (const Edge& e : edges) {
    analytic_problem.AddResidualBlock(new RtfAnalyticEdge(e.z), nullptr, analytic_blocks[e.i].data(),
                                      analytic_blocks[e.j].data());
  }
  for (auto& b : analytic_blocks) analytic_problem.SetManifold(b.data(), &manifold);
  analytic_problem.SetParameterBlockConstant(analytic_blocks[0].data());

  // Ceres' own: a unit quaternion (x, y, z, w) and a translation per pose.
  std::vector<std::array<double, 4>> quaternions(kNodes);
  std::vector<std::array<double, 3>> translations(kNodes);
  for (std::size_t i = 0; i < kNodes; ++i) {
    const Eigen::Quaterniond q = initial[i].rotation().to_quaternion();
    quaternions[i] = {q.x(), q.y(), q.z(), q.w()};
    const Eigen::Vector3d& t = initial[i].translation().eigen();
    translations[i] = {t.x(), t.y(), t.z()};
  }
  ceres::EigenQuaternionManifold quaternion_manifold;
  ceres::Problem quaternion_problem(problem_options);
  for (const Edge& e : edges) {
    quaternion_problem.AddResidualBlock(
        new ceres::AutoDiffCostFunction<QuaternionEdge, 6, 4, 3, 4, 3>(new QuaternionEdge{e.z}), nullptr,
        quaternions[e.i].data(), translations[e.i].data(), quaternions[e.j].data(), translations[e.j].data());
  }
  for (auto& q : quaternions) quaternion_problem.SetManifold(q.data(), &quaternion_manifold);
  quaternion_problem.SetParameterBlockConstant(quaternions[0].data());
  quaternion_problem.SetParameterBlockConstant(translations[0].data());

  const auto solve = [](ceres::Problem& problem, ceres::Solver::Summary& summary) {
    const auto start = std::chrono::steady_clock::now();
    ceres::Solve(solver_options(), &problem, &summary);
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  };
  ceres::Solver::Summary rtf_summary, analytic_summary, quaternion_summary;
  const double rtf_ms = solve(rtf_problem, rtf_summary);
  const double analytic_ms = solve(analytic_problem, analytic_summary);
  const double quaternion_ms = solve(quaternion_problem, quaternion_summary);

  // The three optima, each polished by Gauss-Newton, pose by pose (as twists between them).
  std::vector<Pose> with_autodiff, with_analytic, with_quaternions;
  for (std::size_t i = 0; i < kNodes; ++i) {
    with_autodiff.push_back(rtf::from_ceres_block<Pose>(blocks[i].data()));
    with_analytic.push_back(rtf::from_ceres_block<Pose>(analytic_blocks[i].data()));
    with_quaternions.push_back(QuaternionEdge::pose(quaternions[i].data(), translations[i].data()));
  }
  const auto largest_difference_of = [&] {
    double largest = 0;
    for (std::size_t i = 0; i < kNodes; ++i) {
      largest = std::max({largest, rtf::rminus(with_autodiff[i], with_quaternions[i]).norm(),
                          rtf::rminus(with_analytic[i], with_quaternions[i]).norm()});
    }
    return largest;
  };
  const double solver_difference = largest_difference_of();
  for (auto* poses : {&with_autodiff, &with_analytic, &with_quaternions}) polish(*poses, edges, 3);
  const double largest_difference = largest_difference_of();
  double initial_error = 0, final_error = 0;
  for (std::size_t i = 0; i < kNodes; ++i) {
    initial_error = std::max(initial_error, (initial[i].translation() - truth[i].translation()).norm());
    final_error = std::max(final_error, (with_analytic[i].translation() - truth[i].translation()).norm());
  }
  std::printf("pose graph: %zu poses, %zu edges; largest position error %.3f m before, %.3f m after\n", kNodes,
              edges.size(), initial_error, final_error);
  std::printf("  rtf::CeresManifold<Transform>, autodiff:  cost %.12e, %d iterations, %.1f ms\n",
              rtf_summary.final_cost, int(rtf_summary.iterations.size()) - 1, rtf_ms);
  std::printf("  rtf::CeresManifold<Transform>, analytic:  cost %.12e, %d iterations, %.1f ms\n",
              analytic_summary.final_cost, int(analytic_summary.iterations.size()) - 1, analytic_ms);
  std::printf("  EigenQuaternionManifold + R^3, autodiff:  cost %.12e, %d iterations, %.1f ms\n",
              quaternion_summary.final_cost, int(quaternion_summary.iterations.size()) - 1, quaternion_ms);
  std::printf(
      "  largest difference between the optima (twist norm): %.2e as solved, %.2e each polished by Gauss-Newton\n",
      solver_difference, largest_difference);
  const bool ok = rtf_summary.IsSolutionUsable() && analytic_summary.IsSolutionUsable() &&
                  quaternion_summary.IsSolutionUsable() && largest_difference < 1e-9 && final_error < initial_error &&
                  analytic_summary.iterations.size() <= quaternion_summary.iterations.size();
  std::printf("%s\n", ok ? "pose graph: the three solutions agree" : "pose graph FAILED");
  return ok ? 0 : 1;
}
