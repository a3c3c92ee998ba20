// lecture_walkthrough: every worked example of the rigid-body-transformations lecture, in
// its order, computed with rtf and printed next to the value the lecture gives (typed in
// from the slides, entry by entry). Where a slide has a typo, the note says what it
// prints and which value is right; rtf follows the slide's equations.
#include <rtf/rtf.hpp>

#include "lecture_formulas.hpp"

#include <cmath>
#include <cstdio>
#include <string>

RTF_FRAME(Frame0);  // the lecture's fixed frame o0 x0 y0 z0 (also "World")
RTF_FRAME(Frame1);  // o1 x1 y1 z1
RTF_FRAME(Frame2);  // o2 x2 y2 z2
RTF_FRAME(Plane);   // a 2-D frame
RTF_FRAME(Cam);     // the camera of the world -> image mappings

namespace {

constexpr double pi = 3.141592653589793238462643383279502884;
double deg(double degrees) { return degrees * pi / 180; }

// Prints each comparison as "rtf" and "lecture" rows and counts the mismatches.
class Walkthrough {
 public:
  void section(const char* title) { std::printf("\n== %s\n", title); }
  void note(const char* text) { std::printf("   erratum: %s\n", text); }

  template <class A, class B>
  void matrix(const char* what, const Eigen::MatrixBase<A>& rtf_value, const Eigen::MatrixBase<B>& lecture,
              double tolerance = 1e-12) {
    const double diff = (rtf_value - lecture).cwiseAbs().maxCoeff();
    record(what, diff <= tolerance);
    std::printf("     rtf:     %s\n     lecture: %s\n", rows(rtf_value).c_str(), rows(lecture).c_str());
  }
  void value(const char* what, double rtf_value, double lecture, double tolerance = 1e-12) {
    record(what, std::abs(rtf_value - lecture) <= tolerance);
    std::printf("     rtf: %.6f   lecture: %.6f\n", rtf_value, lecture);
  }
  void fact(const char* what, bool holds) { record(what, holds); }

  int finish() const {
    if (failures_ == 0) {
      std::printf("\nlecture walkthrough: all %d checks match the lecture\n", checks_);
    } else {
      std::printf("\nlecture walkthrough: %d of %d checks MISMATCH\n", failures_, checks_);
    }
    return failures_ == 0 ? 0 : 1;
  }

 private:
  void record(const char* what, bool ok) {
    ++checks_;
    failures_ += ok ? 0 : 1;
    std::printf("  %-68s %s\n", what, ok ? "ok" : "MISMATCH");
  }
  template <class M>
  static std::string rows(const Eigen::MatrixBase<M>& m) {
    std::string s = "[";
    char buffer[32];
    for (Eigen::Index r = 0; r < m.rows(); ++r) {
      for (Eigen::Index c = 0; c < m.cols(); ++c) {
        std::snprintf(buffer, sizeof buffer, c == 0 ? "%.4f" : " %.4f", m(r, c) == 0 ? 0.0 : double(m(r, c)));
        s += buffer;
      }
      s += r + 1 < m.rows() ? "; " : "]";
    }
    return s;
  }
  int checks_ = 0;
  int failures_ = 0;
};

Eigen::Matrix3d m3(double a, double b, double c, double d, double e, double f, double g, double h, double i) {
  return (Eigen::Matrix3d() << a, b, c, d, e, f, g, h, i).finished();
}
Eigen::Matrix4d m4(const Eigen::Matrix3d& r, const Eigen::Vector3d& d) {
  Eigen::Matrix4d h = Eigen::Matrix4d::Identity();
  h.topLeftCorner<3, 3>() = r;
  h.topRightCorner<3, 1>() = d;
  return h;
}

}  // namespace

int main() {
  Walkthrough w;
  const double theta = 0.7, phi = 0.4, psi = -0.5, alpha = 1.1, beta = -0.3, delta = 0.25;
  const double c = std::cos(theta), s = std::sin(theta);

  w.section("Basic transformation matrices");
  w.matrix("isotropic scaling by 2", rtf::Affine<Frame0, Frame0>::scaling(2.0).matrix(),
           Eigen::Vector4d(2, 2, 2, 1).asDiagonal().toDenseMatrix());
  w.matrix("anisotropic scaling by (2, 3, 0.5)",
           rtf::Affine<Frame0, Frame0>::scaling(Eigen::Vector3d(2, 3, 0.5)).matrix(),
           Eigen::Vector4d(2, 3, 0.5, 1).asDiagonal().toDenseMatrix());
  const double shx = 0.5;
  const auto shear = rtf::Affine2<Plane, Plane>::shear(0, 1, shx);  // X' = X + shx Y, Y' = Y
  const rtf::Point2<Plane> sheared = shear * rtf::Point2<Plane>(1, 2);
  w.fact("shear: X' = X + sh_x Y, Y' = Y applied to (1, 2) gives (2, 2)", sheared.x() == 2 && sheared.y() == 2);
  w.note(
      "X_sh is printed as [1 0 0; shx 1 0; 0 0 1], the row-vector form; for column vectors and "
      "X' = X + shx Y the matrix is its transpose");
  w.matrix("shear matrix = transpose of the printed X_sh", shear.matrix(), m3(1, 0, 0, shx, 1, 0, 0, 0, 1).transpose());
  w.matrix("reflection across the x-y plane (z -> -z)",
           rtf::Affine<Frame0, Frame0>::reflection_across_axis_plane(2).matrix(),
           Eigen::Vector4d(1, 1, -1, 1).asDiagonal().toDenseMatrix());
  w.matrix("translation by (1, 2, 3)", rtf::trans<Frame0>(rtf::Vector<Frame0>(1, 2, 3)).matrix(),
           m4(Eigen::Matrix3d::Identity(), Eigen::Vector3d(1, 2, 3)));

  w.note("the x-rotation's 4x4 matrix lacks its last column (0 0 0 1)^T; completed here");
  w.matrix("rotation about x (4x4)", rtf::Transform<Frame0, Frame0>(rtf::rot_x<Frame0>(theta)).matrix(),
           m4(m3(1, 0, 0, 0, c, -s, 0, s, c), Eigen::Vector3d::Zero()));
  const rtf::Point<Frame0> p(0.3, -1.2, 2.0);
  const rtf::Point<Frame0> px = rtf::rot_x<Frame0>(theta) * p;
  w.fact("x' = x, y' = y cos - z sin, z' = y sin + z cos", px.x() == p.x() &&
                                                               std::abs(px.y() - (p.y() * c - p.z() * s)) < 1e-15 &&
                                                               std::abs(px.z() - (p.y() * s + p.z() * c)) < 1e-15);
  w.note(
      "the y-rotation's printed 4x4 matrix is a z-rotation with flipped signs; the text "
      "z' = z cos - x sin, x' = z sin + x cos gives [c 0 s 0; 0 1 0 0; -s 0 c 0; 0 0 0 1]");
  w.matrix("rotation about y (4x4), from the slide's equations",
           rtf::Transform<Frame0, Frame0>(rtf::rot_y<Frame0>(theta)).matrix(),
           m4(m3(c, 0, s, 0, 1, 0, -s, 0, c), Eigen::Vector3d::Zero()));
  w.matrix("rotation about z (4x4)", rtf::Transform<Frame0, Frame0>(rtf::rot_z<Frame0>(theta)).matrix(),
           m4(m3(c, -s, 0, s, c, 0, 0, 0, 1), Eigen::Vector3d::Zero()));

  w.section("Rotation about parallel axes and about any axis");
  // A line parallel to z through (1, 2, 0): translate it onto z, rotate, translate back.
  const rtf::Vector<Frame0> offset(1, 2, 0);
  const auto three_steps = rtf::trans<Frame0>(offset) * rtf::rot_z<Frame0>(theta) * rtf::trans<Frame0>(-offset);
  w.matrix("about a line parallel to z: T(p) Rz T(-p) = rot_about_line",
           rtf::rot_about_line<Frame0>(rtf::Point<Frame0>(1, 2, 0), rtf::Vector<Frame0>(0, 0, 1), theta).matrix(),
           three_steps.matrix());
  // Any line: through q with direction k. Steps 2 and 4 align k with z by the angles of the
  // axis/angle slide, k = (cos a sin b, sin a sin b, cos b): R_align = Ry(-b) Rz(-a).
  const Eigen::Vector3d k = Eigen::Vector3d(1, -2, 2).normalized();
  const double a_k = std::atan2(k.y(), k.x()), b_k = std::acos(k.z());
  const rtf::Vector<Frame0> q(0.5, 1.0, -1.5);
  const auto align = rtf::rot_y<Frame0>(-b_k) * rtf::rot_z<Frame0>(-a_k);
  const auto five_steps =
      rtf::trans<Frame0>(q) * align.inverse() * rtf::rot_z<Frame0>(theta) * align * rtf::trans<Frame0>(-q);
  w.matrix("about any line: T(q) R^-1 Rz R T(-q) = rot_about_line",
           rtf::rot_about_line<Frame0>(rtf::Point<Frame0>(q.eigen()), rtf::Vector<Frame0>(k), theta).matrix(),
           five_steps.matrix());

  w.section("Homogeneous coordinates");
  const double x0 = 2, y0 = 1;
  const Eigen::Matrix3d t_xy = (Eigen::Matrix3d() << 1, 0, x0, 0, 1, y0, 0, 0, 1).finished();
  const Eigen::Matrix3d r_theta = (Eigen::Matrix3d() << c, -s, 0, s, c, 0, 0, 0, 1).finished();
  const Eigen::Matrix3d t_back = (Eigen::Matrix3d() << 1, 0, -x0, 0, 1, -y0, 0, 0, 1).finished();
  w.matrix("2-D rotation about (x, y): C = T(x,y) R T(-x,-y)",
           rtf::rot_about_point<Plane>(rtf::Point2<Plane>(x0, y0), theta).matrix(), t_xy * r_theta * t_back);
  const rtf::Point2<Plane> cartesian = rtf::Homogeneous<Plane, double, 2>(Eigen::Vector3d(4, 6, 2)).to_point();
  w.fact("(x, y, w) = (4, 6, 2) <-> (x/w, y/w) = (2, 3)", cartesian.x() == 2 && cartesian.y() == 3);
  // Two parallel lines, y = 1 and y = 2, each through two points.
  const auto h = [](double x, double y) { return rtf::Homogeneous<Plane, double, 2>(rtf::Point2<Plane>(x, y)); };
  const auto meeting = rtf::meet(rtf::join(h(0, 1), h(1, 1)), rtf::join(h(0, 2), h(3, 2)));
  w.fact("parallel lines meet in projective space, at infinity (w = 0)",
         meeting.is_at_infinity() && !meeting.try_to_point().has_value());
  w.value("  ... in the lines' direction: |x / y| of the meeting point is infinite, y = 0", meeting.eigen().y(), 0.0);

  w.section("World -> camera -> retina -> image, P = K [R | t]");
  const rtf::Rotation<Cam, Frame0> r_cw = rtf::Rotation<Cam, Frame0>::from_euler<rtf::rpy>(0.1, -0.2, 0.3);
  const Eigen::Vector3d centre(1, 2, -5);
  const Eigen::Vector3d t_cw = -(r_cw.matrix() * centre);     // t = -R C
  const double f = 0.008, k_px = 100000, u0 = 320, v0 = 240;  // 8 mm lens, 10 um pixels
  const rtf::Camera<Cam, Frame0> camera(rtf::Intrinsics<double>::from_focal(f, k_px, u0, v0),
                                        rtf::Transform<Cam, Frame0>(r_cw, rtf::Vector<Cam>(t_cw)));
  const Eigen::Vector3d world_point(1.5, 2.5, 3.0);
  const Eigen::Vector3d qc = r_cw.matrix() * world_point + t_cw;  // mapping 1
  const double u = f * qc.x() / qc.z(), v = f * qc.y() / qc.z();  // mapping 2
  const double x_img = k_px * u + u0, y_img = k_px * v + v0;      // mapping 3
  const rtf::Pixel<double> pixel = camera.project(rtf::Point<Frame0>(world_point));
  w.value("mapping 1+2+3, x = k f X^c / Z^c + x0", pixel.u(), x_img, 1e-9);
  w.value("mapping 1+2+3, y = k f Y^c / Z^c + y0", pixel.v(), y_img, 1e-9);
  Eigen::Matrix<double, 3, 4> kr_kt;
  kr_kt << camera.intrinsics().matrix() * r_cw.matrix(), camera.intrinsics().matrix() * t_cw;
  w.matrix("P = (K R  K t)", camera.projection_matrix(), kr_kt, 1e-9);
  w.matrix("K = [fk 0 x0; 0 fk y0; 0 0 1]", camera.intrinsics().matrix(),
           m3(f * k_px, 0, u0, 0, f * k_px, v0, 0, 0, 1));
  w.matrix("the centre of projection C from t = -R C", camera.center().eigen(), centre, 1e-12);

  w.section("Euler angles z-y-z");
  w.note("the slides label this product R_ZYX; it is Rz(phi) Ry(theta) Rz(psi), z-y-z");
  const double cf = std::cos(phi), sf = std::sin(phi), ct = std::cos(theta), st = std::sin(theta);
  const double cp = std::cos(psi), sp = std::sin(psi);
  const auto zyz = rtf::Rotation<Frame0, Frame1>::from_euler<rtf::euler_zyz>(phi, theta, psi);
  w.matrix("R = Rz,phi Ry,theta Rz,psi", zyz.matrix(),
           m3(cf * ct * cp - sf * sp, -cf * ct * sp - sf * cp, cf * st, sf * ct * cp + cf * sp, -sf * ct * sp + cf * cp,
              sf * st, -st * cp, st * sp, ct));
  const auto branches = rtf::lecture::zyz_inverse(zyz.matrix());
  const rtf::EulerAngles<double> e = zyz.to_euler<rtf::euler_zyz>();
  w.value("inverse, sin theta > 0: phi = atan2(r23, r13)", e.angles[0], branches.positive_sin_theta.phi);
  w.value("  theta = atan2(sqrt(r13^2 + r23^2), r33)", e.angles[1], branches.positive_sin_theta.theta);
  w.value("  psi = atan2(r32, -r31)", e.angles[2], branches.positive_sin_theta.psi);
  w.value("inverse, sin theta < 0: phi = atan2(-r23, -r13)", e.alternate[0], branches.negative_sin_theta.phi);
  w.value("  theta = atan2(-sqrt(r13^2 + r23^2), r33)", e.alternate[1], branches.negative_sin_theta.theta);
  w.value("  psi = atan2(-r32, r31)", e.alternate[2], branches.negative_sin_theta.psi);
  const auto both = rtf::Rotation<Frame0, Frame1>::from_euler<rtf::euler_zyz>(e.alternate);
  w.fact("both branches give the same R", both.is_approx(zyz, 1e-12));
  const auto lock0 =
      rtf::Rotation<Frame0, Frame1>::from_euler<rtf::euler_zyz>(phi, 0.0, psi).to_euler<rtf::euler_zyz>();
  w.fact("theta = 0: gimbal lock, only phi + psi is determined",
         lock0.gimbal_lock && lock0.lock == rtf::EulerLock::sum);
  w.value("  phi + psi = atan2(r21, r11)", lock0.angles[0] + lock0.angles[2], phi + psi);
  const auto at_pi = rtf::Rotation<Frame0, Frame1>::from_euler<rtf::euler_zyz>(phi, pi, psi);
  const auto lock_pi = at_pi.to_euler<rtf::euler_zyz>();
  w.fact("theta = pi: gimbal lock, only phi - psi is determined",
         lock_pi.gimbal_lock && lock_pi.lock == rtf::EulerLock::difference);
  w.value("  phi - psi = atan2(-r12, -r11)", rtf::lecture::zyz_difference_at_theta_pi(at_pi.matrix()), phi - psi);
  w.note(
      "at theta = pi the slide's alternative atan2(r21, r22) has a sign slip (r21 = -sin(phi - psi)); "
      "atan2(-r21, r22) is right");
  w.value("  phi - psi = atan2(-r21, r22)", std::atan2(-at_pi.matrix()(1, 0), at_pi.matrix()(1, 1)), phi - psi);

  w.section("Roll-pitch-yaw about the fixed axes, R = Rz,phi Ry,theta Rx,psi");
  const auto rpy = rtf::Rotation<Frame0, Frame1>::from_euler<rtf::rpy>(psi, theta, phi);  // x first
  w.matrix("R_XYZ = Rz,phi Ry,theta Rx,psi", rpy.matrix(),
           m3(cf * ct, -sf * cp + cf * st * sp, sf * sp + cf * st * cp, sf * ct, cf * cp + sf * st * sp,
              -cf * sp + sf * st * cp, -st, ct * sp, ct * cp));
  const auto as_current = rtf::compose<Frame0, Frame1>(rtf::current(rtf::rot_z(phi)), rtf::current(rtf::rot_y(theta)),
                                                       rtf::current(rtf::rot_x(psi)));
  const auto as_fixed = rtf::compose<Frame0, Frame1>(rtf::fixed(rtf::rot_x(psi)), rtf::fixed(rtf::rot_y(theta)),
                                                     rtf::fixed(rtf::rot_z(phi)));
  w.fact("yaw-pitch-roll about fixed axes = roll-pitch-yaw about current axes",
         as_current.is_approx(as_fixed, 1e-15) && as_fixed.is_approx(rpy, 1e-15));
  const auto rpy_lecture = rtf::lecture::rpy_inverse(rpy.matrix());
  const rtf::EulerAngles<double> ea = rpy.to_euler<rtf::rpy>();
  w.value("inverse, cos theta > 0: psi = atan2(r32, r33)", ea.angles[0], rpy_lecture.psi_about_x);
  w.value("  theta = atan2(-r31, sqrt(r11^2 + r21^2))", ea.angles[1], rpy_lecture.theta_about_y);
  w.value("  phi = atan2(r21, r11)", ea.angles[2], rpy_lecture.phi_about_z);
  w.fact("the cos theta < 0 branch (pi - theta) gives the same R",
         rtf::Rotation<Frame0, Frame1>::from_euler<rtf::rpy>(ea.alternate).is_approx(rpy, 1e-12) &&
             std::abs(ea.alternate[1] - (pi - theta)) < 1e-12);
  const auto lock_rpy = rtf::Rotation<Frame0, Frame1>::from_euler<rtf::rpy>(psi, pi / 2, phi).to_euler<rtf::rpy>();
  w.fact("theta = pi/2: gimbal lock, only psi - phi is determined",
         lock_rpy.gimbal_lock && lock_rpy.lock == rtf::EulerLock::difference);
  w.value("  psi - phi", lock_rpy.angles[0] - lock_rpy.angles[2], psi - phi, 1e-12);

  w.section("Similarity transformations");
  const auto r10 = rtf::Rotation<Frame0, Frame1>::from_matrix(m3(0, 0, 1, 0, 1, 0, -1, 0, 0));
  const rtf::Rotation<Frame1, Frame1> b = rtf::rot_z<Frame0>(theta).expressed_in(r10);
  w.matrix("B = (R_1^0)^-1 Rz R_1^0 = [1 0 0; 0 c s; 0 -s c]", b.matrix(), m3(1, 0, 0, 0, c, s, 0, -s, c));

  w.section("Composition about the current and the fixed frame");
  const auto r_current = rtf::compose<Frame0, Frame1>(rtf::current(rtf::rot_y(phi)), rtf::current(rtf::rot_z(theta)));
  w.matrix("phi about current y, then theta about current z: R = Ry,phi Rz,theta", r_current.matrix(),
           m3(cf * ct, -cf * st, sf, st, ct, 0, -sf * ct, sf * st, cf));
  const auto r_prime = rtf::compose<Frame0, Frame1>(rtf::current(rtf::rot_z(theta)), rtf::current(rtf::rot_y(phi)));
  w.note("the first factor of R' = Rz,theta Ry,phi is printed with -s_phi; it is -s_theta");
  w.matrix("theta about current z, then phi about current y: R' = Rz,theta Ry,phi", r_prime.matrix(),
           m3(ct * cf, -st, ct * sf, st * cf, ct, st * sf, -sf, 0, cf));
  w.fact("rotations do not commute: R != R'", !r_current.is_approx(r_prime, 1e-3));
  const auto r_fixed = rtf::compose<Frame0, Frame1>(rtf::current(rtf::rot_y(phi)), rtf::fixed(rtf::rot_z(theta)));
  w.matrix("phi about y0, then theta about the fixed z0: R = Rz,theta Ry,phi", r_fixed.matrix(), r_prime.matrix());
  const auto r_similar = (rtf::rot_y<Frame0>(phi) * rtf::rot_z<Frame0>(theta).expressed_in(rtf::rot_y<Frame0>(phi)));
  w.matrix("  = Ry,phi [Ry,-phi Rz,theta Ry,phi] (by a similarity transformation)", r_similar.matrix(),
           r_fixed.matrix(), 1e-15);
  const auto five = rtf::compose<Frame0, Frame1>(rtf::current(rtf::rot_x(theta)), rtf::current(rtf::rot_z(phi)),
                                                 rtf::fixed(rtf::rot_z(alpha)), rtf::current(rtf::rot_y(beta)),
                                                 rtf::fixed(rtf::rot_x(delta)));
  const Eigen::Matrix3d rx_d = rtf::rot_x<Frame0>(delta).matrix(), rz_a = rtf::rot_z<Frame0>(alpha).matrix();
  const Eigen::Matrix3d rx_t = rtf::rot_x<Frame0>(theta).matrix(), rz_f = rtf::rot_z<Frame0>(phi).matrix();
  const Eigen::Matrix3d ry_b = rtf::rot_y<Frame0>(beta).matrix();
  w.matrix("the five-step sequence: R = Rx,delta Rz,alpha Rx,theta Rz,phi Ry,beta", five.matrix(),
           rx_d * rz_a * rx_t * rz_f * ry_b, 1e-15);
  const auto reversed = rtf::compose<Frame0, Frame1>(rtf::fixed(rtf::rot_x(delta)), rtf::current(rtf::rot_y(beta)),
                                                     rtf::fixed(rtf::rot_z(alpha)), rtf::current(rtf::rot_z(phi)),
                                                     rtf::current(rtf::rot_x(theta)));
  w.matrix("the same steps listed in reverse: R = Rz,alpha Rx,delta Ry,beta Rz,phi Rx,theta", reversed.matrix(),
           rz_a * rx_d * ry_b * rz_f * rx_t, 1e-15);

  w.section("Rotations in three dimensions");
  const auto r2 = rtf::rot<Plane>(theta);
  w.matrix("SO(2): R(-theta) = R(theta)^T = R(theta)^-1", rtf::rot<Plane>(-theta).matrix(), r2.matrix().transpose(),
           1e-15);
  w.matrix("columns of R_1^0 are x1, y1, z1 in frame 0 (n, s, a)", rpy.matrix(),
           (Eigen::Matrix3d() << (rpy * rtf::Vector<Frame1>(1, 0, 0)).eigen(),
            (rpy * rtf::Vector<Frame1>(0, 1, 0)).eigen(), (rpy * rtf::Vector<Frame1>(0, 0, 1)).eigen())
               .finished(),
           1e-15);
  w.fact("R R^T = I and det R = 1",
         (rpy.matrix() * rpy.matrix().transpose() - Eigen::Matrix3d::Identity()).norm() < 1e-15 &&
             std::abs(rpy.matrix().determinant() - 1) < 1e-15);

  w.section("Axis/angle");
  w.note(
      "the first slides say \"60 degrees about y0\" for the last step; the product R_x,60 and the "
      "final slide say x0, which is right");
  const auto r_aa = rtf::compose<Frame0, Frame1>(rtf::fixed(rtf::rot_z(deg(90))), rtf::fixed(rtf::rot_y(deg(30))),
                                                 rtf::fixed(rtf::rot_x(deg(60))));
  const double r3 = std::sqrt(3.0);
  w.matrix("90 about z0, 30 about y0, 60 about x0: R = Rx,60 Ry,30 Rz,90", r_aa.matrix(),
           m3(0, -r3 / 2, 0.5, 0.5, -r3 / 4, -0.75, r3 / 2, 0.25, r3 / 4), 1e-15);
  w.value("Tr(R) = 0", r_aa.matrix().trace(), 0.0, 1e-15);
  const rtf::AxisAngle<double> aa = r_aa.to_axis_angle();
  w.value("theta = acos((Tr R - 1) / 2) = 120 degrees", aa.angle, deg(120), 1e-15);
  w.matrix("k = (1/sqrt3, 1/(2 sqrt3) - 1/2, 1/(2 sqrt3) + 1/2)", aa.axis.transpose(),
           Eigen::RowVector3d(1 / r3, 1 / (2 * r3) - 0.5, 1 / (2 * r3) + 0.5), 1e-15);
  w.matrix("rotation vector r = theta k", r_aa.to_rotation_vector().transpose(), (aa.angle * aa.axis).transpose(),
           1e-15);

  w.section("Rigid motions and homogeneous transformations");
  const rtf::Transform<Frame0, Frame1> h10(rtf::Rotation<Frame0, Frame1>::from_euler<rtf::rpy>(0.2, 0.5, -0.8),
                                           rtf::Vector<Frame0>(1, -2, 0.5));
  const rtf::Transform<Frame1, Frame2> h21(rtf::Rotation<Frame1, Frame2>::from_euler<rtf::rpy>(-1.0, 0.3, 0.4),
                                           rtf::Vector<Frame1>(0.3, 0.7, -1.1));
  const rtf::Point<Frame2> p2(0.4, -0.6, 2.5);
  const Eigen::Matrix3d r1 = h10.rotation().matrix(), r2m = h21.rotation().matrix();
  const Eigen::Vector3d d1 = h10.translation().eigen(), d2 = h21.translation().eigen();
  w.matrix("p0 = R1 R2 p2 + R1 d2 + d1", (h10 * h21 * p2).eigen().transpose(),
           (r1 * r2m * p2.eigen() + r1 * d2 + d1).transpose(), 1e-14);
  w.matrix("H_2^0 = H_1^0 H_2^1 = [R1 R2, d1 + R1 d2; 0 1]", (h10 * h21).matrix(), m4(r1 * r2m, d1 + r1 * d2), 1e-15);
  w.matrix("H^-1 = [R^T, -R^T d; 0 1]", h10.inverse().matrix(), m4(r1.transpose(), -r1.transpose() * d1), 1e-15);
  const Eigen::Matrix4d hm = h10.matrix();
  w.matrix("n, s, a are the directions of x1, y1, z1 in frame 0", hm.topLeftCorner<3, 3>(),
           (Eigen::Matrix3d() << (h10 * rtf::Vector<Frame1>(1, 0, 0)).eigen(),
            (h10 * rtf::Vector<Frame1>(0, 1, 0)).eigen(), (h10 * rtf::Vector<Frame1>(0, 0, 1)).eigen())
               .finished(),
           1e-15);

  const double bb = 0.8, dd = 0.35;
  const auto hx = rtf::compose<Frame0, Frame1>(rtf::current(rtf::rot_x(alpha)), rtf::current(rtf::trans_x(bb)),
                                               rtf::current(rtf::trans_z(dd)), rtf::current(rtf::rot_z(theta)));
  const double ca = std::cos(alpha), sa = std::sin(alpha);
  Eigen::Matrix4d h_lecture;
  h_lecture << ct, -st, 0, bb, ca * st, ca * ct, -sa, -dd * sa, sa * st, sa * ct, ca, dd * ca, 0, 0, 0, 1;
  w.matrix("H = Rot_x,alpha Trans_x,b Trans_z,d Rot_z,theta", hx.matrix(), h_lecture, 1e-15);

  return w.finish();
}
