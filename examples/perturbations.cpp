// perturbations: typed tangents and Jacobians. The README tour's perturbation lines, then a
// Gauss-Newton fit of a pose to point correspondences, written with rplus and the typed
// Jacobian of the action: each step is a Twist of the pose's From frame, because that is
// the side a right Jacobian's columns are on.
#include <rtf/rtf.hpp>

#include <Eigen/Cholesky>

#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

RTF_FRAME(World);
RTF_FRAME(Base);
RTF_FRAME(Tool);

int main() {
  const rtf::Transform<World, Base> T_world_base(rtf::Rotation<World, Base>::from_euler<rtf::rpy>(0, 0, 0.3),
                                                 rtf::Vector<World>(1, 0, 0));
  const rtf::Transform<Base, Tool> T_base_tool(rtf::Rotation<Base, Tool>::identity(), rtf::Vector<Base>(0, 0, 0.5));
  const rtf::Transform<World, Tool> T_world_tool = T_world_base * T_base_tool;

  // A body perturbation of the tool, and the same one seen from World (the adjoint).
  const rtf::Twist<Tool> xi_tool(rtf::Vector<Tool>(0.01, -0.02, 0.03), rtf::Vector<Tool>(0.002, 0.001, -0.003));
  const rtf::Twist<World> xi_world = T_world_tool * xi_tool;
  const rtf::Transform<World, Tool> right = T_world_tool * rtf::exp(xi_tool);
  const rtf::Transform<World, Tool> left = rtf::exp(xi_world) * T_world_tool;
  // T_world_tool * rtf::exp(xi_world) would not compile: a Twist<World> belongs on the left.
  const rtf::Twist<Tool> step = rtf::rminus(right, T_world_tool);
  const bool sides_agree = right.is_approx(left, 1e-12) && step.is_approx(xi_tool, 1e-12);
  std::printf("right and left perturbations %s\n", sides_agree ? "agree" : "MISMATCH");

  // The chain rule with types: d (T_world_base T_base_tool)^-1 / d T_world_base (right).
  const rtf::Jacobian<rtf::Twist<World>, rtf::Twist<Base>> J_inverse_of_product =
      rtf::J_inverse_x(T_world_base * T_base_tool) * rtf::J_compose_x(T_world_base, T_base_tool);
  std::printf("d (T_world_base T_base_tool)^-1 / d T_world_base: %d x %d\n", J_inverse_of_product.rows,
              J_inverse_of_product.cols);

  // Gauss-Newton: find T_world_tool from points p_tool and their noisy world positions. The
  // residual r_i = T * p_i - q_i has the Jacobian J_act_x(T, p_i), a
  // Jacobian<Point<World>, Twist<Tool>>: the step solves in Twist<Tool> and goes on the right.
  std::mt19937_64 rng(7);
  std::normal_distribution<double> noise(0.0, 1e-3);
  std::uniform_real_distribution<double> coordinate(-1.0, 1.0);
  std::vector<rtf::Point<Tool>> p_tool;
  std::vector<rtf::Point<World>> q_world;
  for (int i = 0; i < 50; ++i) {
    // One draw per statement, so that every compiler makes the same points (the order of a
    // call's arguments is unspecified).
    Eigen::Vector3d coordinates, error;
    for (int k = 0; k < 3; ++k) coordinates(k) = coordinate(rng);
    for (int k = 0; k < 3; ++k) error(k) = noise(rng);
    const rtf::Point<Tool> p(coordinates);
    p_tool.push_back(p);
    q_world.push_back(T_world_tool * p + rtf::Vector<World>(error));
  }
  rtf::Transform<World, Tool> estimate;  // start at the identity
  double cost = 0;
  for (int iteration = 0; iteration < 10; ++iteration) {
    Eigen::Matrix<double, 6, 6> normal = Eigen::Matrix<double, 6, 6>::Zero();
    Eigen::Matrix<double, 6, 1> gradient = Eigen::Matrix<double, 6, 1>::Zero();
    cost = 0;
    for (std::size_t i = 0; i < p_tool.size(); ++i) {
      const rtf::Vector<World> r = estimate * p_tool[i] - q_world[i];
      const rtf::Jacobian<rtf::Point<World>, rtf::Twist<Tool>> J = rtf::J_act_x(estimate, p_tool[i]);
      normal += J.matrix().transpose() * J.matrix();
      gradient += J.matrix().transpose() * r.eigen();
      cost += r.squared_norm();
    }
    const rtf::Twist<Tool> delta(Eigen::Matrix<double, 6, 1>(normal.ldlt().solve(-gradient)));
    estimate = rtf::rplus(estimate, delta);
    if (delta.norm() < 1e-12) break;
  }
  const rtf::Twist<Tool> error = rtf::rminus(estimate, T_world_tool);
  std::printf("Gauss-Newton: rms residual %.2e m, pose error %.2e (twist norm)\n",
              std::sqrt(cost / double(p_tool.size())), error.norm());
  const bool fitted = error.norm() < 2e-3;
  std::printf("%s\n", sides_agree && fitted ? "perturbations ok" : "perturbations FAILED");
  return sides_agree && fitted ? 0 : 1;
}
