// rotcalc's accuracy report: every conversion on every input family,
// for the native build of the core and for the WASM module (through
// tests/accuracy/wasm.mjs, a Node coprocess that runs the module's batch
// functions on the very same inputs), next to Eigen's own routines and the
// chapter's literal formulas. Errors are measured against the __float128
// reference of reference.hpp and printed in units of eps = 2^-52.
//
// Every input is the correctly rounded double of an exact (quad) rotation in
// the input's representation, so an error includes the input's own rounding
// (<= 1/2 ulp per number), which no double routine can avoid.
//
//   rotcalc_accuracy [--samples N] [--euler-samples N] [--wasm DRIVER.mjs] [--seed S] [--threads T]
// Exit status: 0 when rotcalc (native and WASM) meets every target of the
// report it prints, 1 when one is missed, 2 on a harness error.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <atomic>
#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "core/batch.hpp"
#include "core/davenport.hpp"
#include "core/keyframes.hpp"
#include "core/matrix.hpp"
#include "reference.hpp"
#include "stats.hpp"

namespace accuracy {
namespace {

using RowMajor3 = Eigen::Matrix<double, 3, 3, Eigen::RowMajor>;

// ---------------------------------------------------------------- routes --
// A route is what a user does through the facade, as a chain of the core's
// batch kernels (src/core/batch.hpp), the same chain wasm.mjs runs through
// the bindings. The ids are the protocol between this file and wasm.mjs.
enum Route : int {
  R_to_q = 1,       // fromMatrix(R)                          -> quaternion
  q_to_R = 2,       // fromQuaternion(q).toMatrix()
  R_q_R = 3,        // fromMatrix(R).toMatrix()
  q_R_q = 4,        // fromMatrix(fromQuaternion(q).toMatrix())
  log_R = 5,        // fromMatrix(R).toRotationVector()
  log_q = 6,        // fromQuaternion(q).toRotationVector()
  exp_R = 7,        // fromRotationVector(e).toMatrix()
  exp_log = 8,      // fromRotationVector(e).toRotationVector()
  aa_q = 9,         // fromQuaternion(q).toAngleAxis()
  aa_R = 10,        // fromMatrix(R).toAngleAxis()
  aa_aa = 11,       // fromAngleAxis(theta, v).toAngleAxis()
  pairs_q = 12,     // fromQuaternion(q).angleAxisPairs()
  euler_q = 13,     // fromEuler(seq, angles)                 -> quaternion
  q_euler = 14,     // fromQuaternion(q).toEuler(seq)
  R_euler = 15,     // fromMatrix(R).toEuler(seq)
  orthonormal = 16,  // fromMatrix(M, { orthonormalize: true }).toMatrix()
  convert_q_R = 17,  // convert('quaternion', q, 'matrix'): R(q) over |q|^2, q not normalised
  dav_q = 18,        // fromDavenport(axes, order, angles)     -> quaternion
  q_dav = 19,        // fromQuaternion(q).toDavenport(axes, order)
  slerp_kf = 20,     // new Slerp(times, rotations).at(t)       (one keyframe problem per element)
  spline_kf = 21     // new RotationSpline(times, rotations).at(t), and its coefficients
};

// Davenport axes, by index (Sequence::axes[0] of the routes dav_q, q_dav;
// wasm.mjs holds the same table): consecutive axes orthogonal, none a
// coordinate axis, not unit, lambda (n1 to n3 about n2) pi/2, general, 0.
constexpr int davenport_sets = 3;
const double davenport_axes_table[davenport_sets][9] = {
    {1, 1, 0, 0, 0, 1, 1, -1, 0},
    {1, 2, 3, 3, 0, -1, 1, 5, 3},
    {1, 2, 3, 3, 0, -1, 1, 2, 3},
};

// A keyframe problem (slerp_kf, spline_kf): kf_keys times, kf_keys unit
// quaternions, kf_times evaluation times; the spline also returns its
// coefficients (9 per segment), so each implementation's rotations are
// checked against its own cubic evaluated in quad.
constexpr int kf_keys = 5, kf_times = 8;
constexpr int kf_input = kf_keys + 4 * kf_keys + kf_times;
constexpr int kf_coefficients = 9 * (kf_keys - 1);

struct Sequence {
  int axes[3];
  bool intrinsic;
  std::string name;  // SciPy's text: lower case extrinsic, upper case intrinsic
};

std::vector<Sequence> all_sequences() {
  const char* names[] = {"xyz", "xzy", "yxz", "yzx", "zxy", "zyx",
                         "xyx", "xzx", "yxy", "yzy", "zxz", "zyz"};
  std::vector<Sequence> out;
  for (int intrinsic = 0; intrinsic < 2; ++intrinsic)
    for (const char* n : names) {
      Sequence s{{n[0] - 'x', n[1] - 'x', n[2] - 'x'}, intrinsic == 1, n};
      if (intrinsic)
        for (char& c : s.name) c = static_cast<char>(c - 'a' + 'A');
      out.push_back(s);
    }
  return out;
}

rotcalc::EulerSequence core_sequence(const Sequence& s) {
  rotcalc::EulerSequence e;
  for (int k = 0; k < 3; ++k) e.axes[k] = s.axes[k];
  e.intrinsic = s.intrinsic;
  return e;
}

int input_size(Route r) {
  switch (r) {
    case R_to_q: case R_q_R: case log_R: case aa_R: case R_euler: case orthonormal: return 9;
    case q_to_R: case q_R_q: case log_q: case aa_q: case pairs_q: case q_euler: case convert_q_R: return 4;
    case exp_R: case exp_log: case euler_q: return 3;
    case aa_aa: return 4;
    case dav_q: return 3;
    case q_dav: return 4;
    case slerp_kf: case spline_kf: return kf_input;
  }
  return 0;
}
int output_size(Route r) {
  switch (r) {
    case R_to_q: case q_R_q: case euler_q: return 4;
    case q_to_R: case R_q_R: case exp_R: case orthonormal: case convert_q_R: return 9;
    case log_R: case log_q: case exp_log: case q_euler: case R_euler: return 3;
    case aa_q: case aa_R: case aa_aa: return 4;
    case pairs_q: return 10;
    case dav_q: return 4;
    case q_dav: return 3;
    case slerp_kf: return 4 * kf_times;
    case spline_kf: return 4 * kf_times + kf_coefficients;
  }
  return 0;
}

// ------------------------------------------------------- native rotcalc --
bool ok(const rotcalc::BatchResult& r, Route route) {
  if (r.status == rotcalc::Status::ok) return true;
  std::fprintf(stderr, "accuracy: native route %d rejected element %zu (status %d)\n", route,
               r.index, static_cast<int>(r.status));
  return false;
}

std::vector<double> run_native(Route route, const Sequence* seq, const std::vector<double>& in,
                               std::size_t n) {
  using rotcalc::EulerSequence;
  std::vector<double> out(n * output_size(route), NAN), q(4 * n), mid(9 * n);
  const double* x = in.data();
  double* o = out.data();
  const double tol = 1e-6;
  bool good = true;
  const EulerSequence es = seq ? core_sequence(*seq) : EulerSequence{};
  switch (route) {
    case R_to_q: good = ok(rotcalc::from_matrices(x, n, tol, false, o, nullptr), route); break;
    case q_to_R:
      good = ok(rotcalc::from_quaternions(x, n, true, q.data()), route);
      rotcalc::to_matrices(q.data(), n, o);
      break;
    case R_q_R:
      good = ok(rotcalc::from_matrices(x, n, tol, false, q.data(), nullptr), route);
      rotcalc::to_matrices(q.data(), n, o);
      break;
    case convert_q_R: {
      rotcalc::Representation from, to;
      to.kind = rotcalc::Kind::matrix;
      good = ok(rotcalc::convert(from, x, n, to, rotcalc::ConvertOptions{}, o), route);
      break;
    }
    case q_R_q:
      good = ok(rotcalc::from_quaternions(x, n, true, q.data()), route);
      rotcalc::to_matrices(q.data(), n, mid.data());
      good = good && ok(rotcalc::from_matrices(mid.data(), n, tol, false, o, nullptr), route);
      break;
    case log_R:
      good = ok(rotcalc::from_matrices(x, n, tol, false, q.data(), nullptr), route);
      rotcalc::to_rotation_vectors(q.data(), n, 1.0, o);
      break;
    case log_q:
      good = ok(rotcalc::from_quaternions(x, n, true, q.data()), route);
      rotcalc::to_rotation_vectors(q.data(), n, 1.0, o);
      break;
    case exp_R:
      good = ok(rotcalc::from_rotation_vectors(x, n, 1.0, q.data()), route);
      rotcalc::to_matrices(q.data(), n, o);
      break;
    case exp_log:
      good = ok(rotcalc::from_rotation_vectors(x, n, 1.0, q.data()), route);
      rotcalc::to_rotation_vectors(q.data(), n, 1.0, o);
      break;
    case aa_q:
      good = ok(rotcalc::from_quaternions(x, n, true, q.data()), route);
      rotcalc::to_angle_axis(q.data(), n, 1.0, o);
      break;
    case aa_R:
      good = ok(rotcalc::from_matrices(x, n, tol, false, q.data(), nullptr), route);
      rotcalc::to_angle_axis(q.data(), n, 1.0, o);
      break;
    case aa_aa:
      good = ok(rotcalc::from_angle_axis(x, n, 1.0, q.data()), route);
      rotcalc::to_angle_axis(q.data(), n, 1.0, o);
      break;
    case pairs_q:
      good = ok(rotcalc::from_quaternions(x, n, true, q.data()), route);
      rotcalc::to_angle_axis_pairs(q.data(), n, 1.0, o);
      break;
    case euler_q: good = ok(rotcalc::from_euler(es, x, n, 1.0, o), route); break;
    case q_euler:
      good = ok(rotcalc::from_quaternions(x, n, true, q.data()), route);
      rotcalc::to_euler(es, q.data(), n, 1.0, o, nullptr);
      break;
    case R_euler:
      good = ok(rotcalc::from_matrices(x, n, tol, false, q.data(), nullptr), route);
      rotcalc::to_euler(es, q.data(), n, 1.0, o, nullptr);
      break;
    case orthonormal:
      good = ok(rotcalc::from_matrices(x, n, 0.0, true, q.data(), nullptr), route);
      rotcalc::to_matrices(q.data(), n, o);
      break;
    case dav_q:
      good = ok(rotcalc::from_davenport(davenport_axes_table[seq->axes[0]], seq->intrinsic, x, n, 1.0, o), route);
      break;
    case q_dav:
      good = ok(rotcalc::from_quaternions(x, n, true, q.data()), route);
      good = good && ok(rotcalc::to_davenport(davenport_axes_table[seq->axes[0]], seq->intrinsic, q.data(), n, 1.0, o, nullptr), route);
      break;
    case slerp_kf:
    case spline_kf:
      for (std::size_t i = 0; i < n && good; ++i) {
        const double* p = x + kf_input * i;
        const double *times = p, *keys = p + kf_keys, *t = p + 5 * kf_keys;
        double* r = o + output_size(route) * i;
        if (route == slerp_kf) {
          double rv[3 * (kf_keys - 1)];
          rotcalc::segment_rotation_vectors(keys, kf_keys, rv);
          good = ok(rotcalc::keyframe_slerp(times, keys, rv, kf_keys, t, kf_times, r), route);
        } else {
          double* c = r + 4 * kf_times;
          good = ok(rotcalc::spline_coefficients(times, keys, kf_keys, c), route) &&
                 ok(rotcalc::spline_evaluate(times, keys, c, kf_keys, t, kf_times, 0, r), route);
        }
      }
      break;
  }
  if (!good) std::fill(out.begin(), out.end(), NAN);
  return out;
}

// ------------------------------------------------------ WASM coprocess --
// Protocol (native byte order): request = int32 route, axes[3], intrinsic,
// n, then n * input_size doubles; reply = int32 status, int32 0, then
// n * output_size doubles. Route 0 ends the session.
class Wasm {
 public:
  bool start(const std::string& driver) {
    int to_child[2], from_child[2];
    if (pipe(to_child) != 0 || pipe(from_child) != 0) return false;
    pid_ = fork();
    if (pid_ < 0) return false;
    if (pid_ == 0) {
      dup2(to_child[0], 0);
      dup2(from_child[1], 1);
      close(to_child[0]), close(to_child[1]), close(from_child[0]), close(from_child[1]);
      execlp("node", "node", driver.c_str(), static_cast<char*>(nullptr));
      std::perror("accuracy: exec node");
      _exit(127);
    }
    close(to_child[0]);
    close(from_child[1]);
    out_ = to_child[1];
    in_ = from_child[0];
    return true;
  }
  bool running() const { return pid_ > 0; }

  std::vector<double> run(Route route, const Sequence* seq, const std::vector<double>& in,
                          std::size_t n) {
    const std::lock_guard<std::mutex> lock(mutex_);  // one request at a time on the pipe
    const std::int32_t header[6] = {route,
                                    seq ? seq->axes[0] : 0,
                                    seq ? seq->axes[1] : 0,
                                    seq ? seq->axes[2] : 0,
                                    seq && seq->intrinsic ? 1 : 0,
                                    static_cast<std::int32_t>(n)};
    std::vector<double> out(n * output_size(route));
    std::int32_t reply[2] = {0, 0};
    if (!write_all(header, sizeof header) ||
        !write_all(in.data(), n * input_size(route) * sizeof(double)) ||
        !read_all(reply, sizeof reply) || !read_all(out.data(), out.size() * sizeof(double))) {
      std::fprintf(stderr, "accuracy: the WASM driver stopped answering\n");
      std::exit(2);
    }
    if (reply[0] != 0) {
      std::fprintf(stderr, "accuracy: WASM route %d rejected an input (status %d)\n", route,
                   reply[0]);
      std::fill(out.begin(), out.end(), NAN);
    }
    return out;
  }

  void stop() {
    if (pid_ <= 0) return;
    const std::int32_t header[6] = {0, 0, 0, 0, 0, 0};
    write_all(header, sizeof header);
    close(out_);
    close(in_);
    int status = 0;
    waitpid(pid_, &status, 0);
    pid_ = -1;
  }

 private:
  bool write_all(const void* p, std::size_t bytes) {
    const char* c = static_cast<const char*>(p);
    while (bytes > 0) {
      const ssize_t k = write(out_, c, bytes);
      if (k <= 0) return false;
      c += k, bytes -= static_cast<std::size_t>(k);
    }
    return true;
  }
  bool read_all(void* p, std::size_t bytes) {
    char* c = static_cast<char*>(p);
    while (bytes > 0) {
      const ssize_t k = read(in_, c, bytes);
      if (k <= 0) return false;
      c += k, bytes -= static_cast<std::size_t>(k);
    }
    return true;
  }
  pid_t pid_ = -1;
  int out_ = -1, in_ = -1;
  std::mutex mutex_;
};

// ---------------------------------------------------------- Eigen 3.4 --
// Eigen's own routines, as an Eigen user would call them.
Eigen::Quaterniond eigen_q(const double* p) { return Eigen::Quaterniond(p[0], p[1], p[2], p[3]); }
void put_q(const Eigen::Quaterniond& q, double* o) {
  o[0] = q.w(), o[1] = q.x(), o[2] = q.y(), o[3] = q.z();
}
void put_R(const Eigen::Matrix3d& R, double* o) {
  Eigen::Map<RowMajor3> m(o);
  m = R;
}
Eigen::Matrix3d get_R(const double* p) { return Eigen::Map<const RowMajor3>(p); }
void put_aa(const Eigen::AngleAxisd& a, double* o) {
  o[0] = a.angle(), o[1] = a.axis().x(), o[2] = a.axis().y(), o[3] = a.axis().z();
}
void put_e(const Eigen::AngleAxisd& a, double* o) {
  const Eigen::Vector3d e = a.angle() * a.axis();
  o[0] = e.x(), o[1] = e.y(), o[2] = e.z();
}
Eigen::AngleAxisd eigen_aa_of_e(const double* e) {
  const Eigen::Vector3d v(e[0], e[1], e[2]);
  const double t = v.norm();
  return t == 0.0 ? Eigen::AngleAxisd::Identity() : Eigen::AngleAxisd(t, v / t);
}
// Eigen's eulerAngles(a0, a1, a2) is the intrinsic sequence; an extrinsic one
// is the reversed intrinsic sequence with the angles reversed.
void eigen_euler(const Sequence& s, const Eigen::Matrix3d& R, double* o) {
  if (s.intrinsic) {
    const Eigen::Vector3d e = R.eulerAngles(s.axes[0], s.axes[1], s.axes[2]);
    o[0] = e[0], o[1] = e[1], o[2] = e[2];
  } else {
    const Eigen::Vector3d e = R.eulerAngles(s.axes[2], s.axes[1], s.axes[0]);
    o[0] = e[2], o[1] = e[1], o[2] = e[0];
  }
}

std::vector<double> run_eigen(Route route, const Sequence* seq, const std::vector<double>& in,
                              std::size_t n) {
  using Eigen::AngleAxisd;
  using Eigen::Quaterniond;
  const int is = input_size(route), os = output_size(route);
  if (route >= dav_q) return {};  // Eigen has no Davenport angles or keyframe interpolation
  std::vector<double> out(n * os, NAN);
  for (std::size_t i = 0; i < n; ++i) {
    const double* x = in.data() + is * i;
    double* o = out.data() + os * i;
    switch (route) {
      case R_to_q: put_q(Quaterniond(get_R(x)), o); break;
      case q_to_R: put_R(eigen_q(x).toRotationMatrix(), o); break;
      case convert_q_R: put_R(eigen_q(x).toRotationMatrix(), o); break;
      case R_q_R: put_R(Quaterniond(get_R(x)).toRotationMatrix(), o); break;
      case q_R_q: put_q(Quaterniond(eigen_q(x).toRotationMatrix()), o); break;
      case log_R: put_e(AngleAxisd(get_R(x)), o); break;
      case log_q: put_e(AngleAxisd(eigen_q(x)), o); break;
      case exp_R: put_R(eigen_aa_of_e(x).toRotationMatrix(), o); break;
      case exp_log: put_e(AngleAxisd(Quaterniond(eigen_aa_of_e(x))), o); break;
      case aa_q: put_aa(AngleAxisd(eigen_q(x)), o); break;
      case aa_R: put_aa(AngleAxisd(get_R(x)), o); break;
      case aa_aa:
        put_aa(AngleAxisd(Quaterniond(AngleAxisd(x[0], Eigen::Vector3d(x[1], x[2], x[3])))), o);
        break;
      case pairs_q: return {};  // no such routine
      case euler_q: {
        Quaterniond q[3];
        for (int k = 0; k < 3; ++k)
          q[k] = Quaterniond(AngleAxisd(x[k], Eigen::Vector3d::Unit(seq->axes[k])));
        put_q(seq->intrinsic ? q[0] * q[1] * q[2] : q[2] * q[1] * q[0], o);
        break;
      }
      case q_euler: eigen_euler(*seq, eigen_q(x).toRotationMatrix(), o); break;
      case R_euler: eigen_euler(*seq, get_R(x), o); break;
      case orthonormal:  // the common shortcut; Eigen has no Procrustes routine
        put_R(Quaterniond(get_R(x)).normalized().toRotationMatrix(), o);
        break;
    }
  }
  return out;
}

// ------------------------------------------- the chapter, literally --
// Eq. 1.40: theta = arccos((trace R - 1) / 2), v = [r32 - r23, r13 - r31,
// r21 - r12] / (2 sin theta); no clamping, no special cases (NaN is counted).
void chapter_angle_axis(const double* R, double* o) {
  const double theta = std::acos((R[0] + R[4] + R[8] - 1.0) / 2.0);
  const double k = 1.0 / (2.0 * std::sin(theta));
  o[0] = theta, o[1] = k * (R[7] - R[5]), o[2] = k * (R[2] - R[6]), o[3] = k * (R[3] - R[1]);
}
// Eq. 1.54: R = I + (sin theta / theta) [e]x + ((1 - cos theta) / theta^2) [e]x^2.
void chapter_exp(const double* e, double* o) {
  const double t = std::sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]);
  Eigen::Matrix3d E;
  E << 0, -e[2], e[1], e[2], 0, -e[0], -e[1], e[0], 0;
  put_R(Eigen::Matrix3d::Identity() + (std::sin(t) / t) * E + ((1 - std::cos(t)) / (t * t)) * E * E,
        o);
}

std::vector<double> run_chapter(Route route, const Sequence*, const std::vector<double>& in,
                                std::size_t n) {
  const int is = input_size(route), os = output_size(route);
  if (route != log_R && route != exp_R && route != exp_log && route != aa_R) return {};
  std::vector<double> out(n * os, NAN);
  for (std::size_t i = 0; i < n; ++i) {
    const double* x = in.data() + is * i;
    double* o = out.data() + os * i;
    double aa[4], R[9];
    switch (route) {
      case aa_R: chapter_angle_axis(x, o); break;
      case log_R:
        chapter_angle_axis(x, aa);
        o[0] = aa[0] * aa[1], o[1] = aa[0] * aa[2], o[2] = aa[0] * aa[3];
        break;
      case exp_R: chapter_exp(x, o); break;
      case exp_log:
        chapter_exp(x, R);
        chapter_angle_axis(R, aa);
        o[0] = aa[0] * aa[1], o[1] = aa[0] * aa[2], o[2] = aa[0] * aa[3];
        break;
      default: break;
    }
  }
  return out;
}

// --------------------------------------------------------------- report --
enum Impl { impl_native = 0, impl_wasm = 1, impl_eigen = 2, impl_chapter = 3, impls = 4 };
const char* impl_names[impls] = {"rotcalc native", "rotcalc WASM", "Eigen 3.4", "chapter eq."};

struct Row {
  std::string conversion, measure, family;
  std::optional<double> target;  // rotcalc (native and WASM) must be <= target
  Stat stat[impls];
};

class Report {
 public:
  Row& row(const std::string& conversion, const std::string& measure, const std::string& family,
           std::optional<double> target) {
    const std::string key = conversion + "|" + measure + "|" + family;
    auto it = index_.find(key);
    if (it != index_.end()) return rows_[it->second];
    index_[key] = rows_.size();
    rows_.push_back({conversion, measure, family, target, {}});
    return rows_.back();
  }
  const std::vector<Row>& rows() const { return rows_; }
  void merge(const Report& other) {
    for (const Row& r : other.rows_) {
      Row& mine = row(r.conversion, r.measure, r.family, r.target);
      for (int k = 0; k < impls; ++k) mine.stat[k].merge(r.stat[k]);
    }
  }

 private:
  std::vector<Row> rows_;
  std::map<std::string, std::size_t> index_;
};

// ------------------------------------------------------------- families --
// D families: a rotation named by an exact angle in [0, pi] and unit axis.
struct RotationRef {
  quad theta;
  Vec axis;
  Quat q;  // canonical: theta in [0, pi] gives w >= 0
  Mat R;
};

RotationRef rotation(quad theta, const Vec& axis) {
  RotationRef r;
  r.theta = theta;
  r.axis = unit(axis);
  r.q = from_angle_axis(theta, r.axis);
  r.R = matrix(r.q);
  return r;
}

struct Rng {
  explicit Rng(std::uint64_t seed) : gen(seed) {}
  double uniform(double a, double b) { return std::uniform_real_distribution<double>(a, b)(gen); }
  double normal() { return std::normal_distribution<double>()(gen); }
  Vec direction() {  // uniform on the sphere
    Vec v;
    do v = {normal(), normal(), normal()};
    while (norm(v) < 1e-3);
    return v;
  }
  std::mt19937_64 gen;
};

std::vector<RotationRef> family_D(int which, std::size_t n, Rng& rng) {
  std::vector<RotationRef> out;
  if (which == 5) {
    // Every exact case: the 24 rotations of the cube (identity, multiples of
    // 90 deg about the coordinate axes, 180 deg about the face diagonals,
    // 120 deg about the body diagonals) and pi about the body diagonals.
    const quad h = pi_q / 2, t = 2 * pi_q / 3;
    out.push_back(rotation(0, {1, 0, 0}));
    for (int a = 0; a < 3; ++a)
      for (int s : {1, -1}) {
        Vec v{0, 0, 0};
        v[a] = s;
        out.push_back(rotation(h, v));
      }
    for (int a = 0; a < 3; ++a) {
      Vec v{0, 0, 0};
      v[a] = 1;
      out.push_back(rotation(pi_q, v));
    }
    for (int a = 0; a < 3; ++a)
      for (int s : {1, -1}) {
        Vec v{0, 0, 0};
        v[a] = 1, v[(a + 1) % 3] = s;
        out.push_back(rotation(pi_q, v));
      }
    for (int sy : {1, -1})
      for (int sz : {1, -1}) {
        out.push_back(rotation(t, {1, quad(sy), quad(sz)}));
        out.push_back(rotation(t, {-1, quad(-sy), quad(-sz)}));
        out.push_back(rotation(pi_q, {1, quad(sy), quad(sz)}));
      }
    return out;
  }
  out.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec axis = rng.direction();
    quad theta = 0;
    switch (which) {
      case 1:
        do theta = rng.uniform(0.0, M_PI);
        while (theta == 0);
        break;
      case 2: theta = std::pow(10.0, rng.uniform(-16.0, -8.0)); break;
      case 3: theta = pi_q - quad(std::pow(10.0, rng.uniform(-16.0, -8.0))); break;
      case 4: theta = M_PI; break;  // fl(pi), 1.2e-16 short of a half turn
    }
    out.push_back(rotation(theta, axis));
  }
  return out;
}

double to_d(quad x) { return static_cast<double>(x); }

// Inputs of the D families, each the rounded exact value.
struct RotationInputs {
  std::vector<double> R, q, e, aa;
};
RotationInputs inputs(const std::vector<RotationRef>& refs) {
  RotationInputs in;
  for (const RotationRef& r : refs) {
    for (quad x : r.R) in.R.push_back(to_d(x));
    for (quad x : {r.q.w, r.q.x, r.q.y, r.q.z}) in.q.push_back(to_d(x));
    for (int k = 0; k < 3; ++k) in.e.push_back(to_d(r.theta * r.axis[k]));
    in.aa.push_back(to_d(r.theta));
    for (int k = 0; k < 3; ++k) in.aa.push_back(to_d(r.axis[k]));
  }
  return in;
}

// --------------------------------------------------------------- measures --
double entry_error(const double* R, const Mat& ref) {  // max |R_ij - R_ij,ref| / eps
  quad worst = 0;
  for (int i = 0; i < 9; ++i) worst = std::max(worst, qabs(quad(R[i]) - ref[i]));
  if (std::isnan(R[0] + R[1] + R[2] + R[3] + R[4] + R[5] + R[6] + R[7] + R[8])) return NAN;
  return to_d(worst) / eps;
}

double norm_error(const double* q) {  // | |q| - 1 | / eps
  const quad n = sqrtq(quad(q[0]) * q[0] + quad(q[1]) * q[1] + quad(q[2]) * q[2] + quad(q[3]) * q[3]);
  return to_d(qabs(n - 1)) / eps;
}

// |e - e_ref| for a rotation vector, against the two representatives of the
// rotation near |e| = pi: theta v and -(2 pi - theta) v (equal at theta = pi).
struct VectorError {
  double absolute, relative;
};
VectorError vector_error(const double* e, const RotationRef& r) {
  quad best = -1;
  for (int rep = 0; rep < 2; ++rep) {
    const quad len = rep == 0 ? r.theta : r.theta - 2 * pi_q;
    quad d2 = 0;
    for (int k = 0; k < 3; ++k) {
      const quad d = quad(e[k]) - len * r.axis[k];
      d2 += d * d;
    }
    const quad d = sqrtq(d2);
    if (best < 0 || d < best) best = d;
  }
  if (std::isnan(e[0] + e[1] + e[2])) return {NAN, NAN};
  return {to_d(best) / eps, r.theta > 0 ? to_d(best / r.theta) / eps : NAN};
}

// Angle and axis of an angle-axis pair against the reference [theta, v]. The
// pair [2 pi - theta, -v] names the same rotation; near pi it is the one a
// rounded input may well give, so an opposite axis is compared that way.
struct PairError {
  double angle, axis;
};
PairError pair_error(const double* aa, quad theta, const Vec& v, bool axis_free) {
  if (std::isnan(aa[0] + aa[1] + aa[2] + aa[3])) return {NAN, NAN};
  quad dot = 0;
  for (int k = 0; k < 3; ++k) dot += aa[1 + k] * v[k];
  const bool flip = !axis_free && dot < 0 && theta > pi_q / 2;
  quad a = qabs(quad(aa[0]) - theta);
  if (flip) a = qabs((2 * pi_q - aa[0]) - theta);
  quad d2 = 0;
  for (int k = 0; k < 3; ++k) {
    const quad d = quad(aa[1 + k]) - (flip ? -v[k] : v[k]);
    d2 += d * d;
  }
  return {to_d(a) / eps, axis_free ? 0.0 : to_d(sqrtq(d2)) / eps};
}

// Where the axis is asked to ulps: 1e-6 <= theta <= pi - 1e-6 (away from the ends, where it is ill-conditioned).
bool axis_well_conditioned(quad theta) { return theta >= quad(1e-6) && pi_q - theta >= quad(1e-6); }

// ------------------------------------------------------------ evaluation --
struct Runner {
  Wasm* driver;
  std::vector<double> outputs[impls];

  void run(Route route, const Sequence* seq, const std::vector<double>& in, std::size_t n) {
    outputs[impl_native] = run_native(route, seq, in, n);
    outputs[impl_wasm] = driver && driver->running() ? driver->run(route, seq, in, n) : std::vector<double>{};
    outputs[impl_eigen] = run_eigen(route, seq, in, n);
    outputs[impl_chapter] = run_chapter(route, seq, in, n);
  }
  const double* out(int impl, Route route, std::size_t i) const {
    return outputs[impl].empty() ? nullptr : outputs[impl].data() + output_size(route) * i;
  }
};

std::optional<double> none() { return std::nullopt; }

void evaluate_D(Report& report, Wasm* wasm, const std::string& fam,
                const std::vector<RotationRef>& refs) {
  const std::size_t n = refs.size();
  const RotationInputs in = inputs(refs);
  const bool d2 = fam == "D2";
  Runner runner{wasm, {}};

  auto each = [&](Route route, const std::vector<double>& input, auto&& measure) {
    runner.run(route, nullptr, input, n);
    for (int impl = 0; impl < impls; ++impl)
      for (std::size_t i = 0; i < n; ++i)
        if (const double* o = runner.out(impl, route, i)) measure(impl, i, o);
  };
  auto add = [&](const char* conv, const char* measure, std::optional<double> target, int impl,
                 double value) { report.row(conv, measure, fam, target).stat[impl].add(value); };

  each(R_to_q, in.R, [&](int impl, std::size_t i, const double* o) {
    add("R -> q", "rotation", none(), impl, rotation_error(refs[i].q, quat(o)) / eps);
    add("R -> q", "| |q| - 1 |", 2.0, impl, norm_error(o));
  });
  each(q_to_R, in.q, [&](int impl, std::size_t i, const double* o) {
    add("q -> R", "entry", none(), impl, entry_error(o, refs[i].R));
  });
  each(convert_q_R, in.q, [&](int impl, std::size_t i, const double* o) {
    add("q -> R (convert, q as given)", "entry", 4.0, impl, entry_error(o, refs[i].R));
  });
  each(R_q_R, in.R, [&](int impl, std::size_t i, const double* o) {
    add("R -> q -> R", "entry", 4.0, impl, entry_error(o, refs[i].R));
  });
  each(q_R_q, in.q, [&](int impl, std::size_t i, const double* o) {
    add("q -> R -> q", "rotation", 4.0, impl, rotation_error(refs[i].q, quat(o)) / eps);
    add("q -> R -> q", "| |q| - 1 |", 2.0, impl, norm_error(o));
  });
  auto log_measures = [&](const char* conv) {
    return [&, conv](int impl, std::size_t i, const double* o) {
      const VectorError e = vector_error(o, refs[i]);
      add(conv, "absolute", d2 ? none() : std::optional<double>(8.0), impl, e.absolute);
      if (refs[i].theta > 0) add(conv, "relative", d2 ? std::optional<double>(2.0) : none(), impl, e.relative);
    };
  };
  each(log_R, in.R, log_measures("log: R -> e"));
  each(log_q, in.q, log_measures("log: q -> e"));
  each(exp_R, in.e, [&](int impl, std::size_t i, const double* o) {
    add("exp: e -> R", "entry", 6.0, impl, entry_error(o, refs[i].R));
  });
  each(exp_log, in.e, [&](int impl, std::size_t i, const double* o) {
    const VectorError e = vector_error(o, refs[i]);
    add("exp -> log: e -> e", "absolute", 8.0, impl, e.absolute);
    if (refs[i].theta > 0) add("exp -> log: e -> e", "relative", d2 ? std::optional<double>(2.0) : none(), impl, e.relative);
  });
  auto aa_measures = [&](const char* conv) {
    return [&, conv](int impl, std::size_t i, const double* o) {
      const RotationRef& r = refs[i];
      const PairError p = pair_error(o, r.theta, r.axis, r.theta == 0);
      add(conv, "angle", 4.0, impl, p.angle);
      if (r.theta == 0) return;
      if (axis_well_conditioned(r.theta)) add(conv, "axis", 8.0, impl, p.axis);
      else add(conv, "axis, theta<1e-6 or >pi-1e-6", none(), impl, p.axis);
    };
  };
  each(aa_q, in.q, aa_measures("angle-axis: q -> [t,v]"));
  each(aa_R, in.R, aa_measures("angle-axis: R -> [t,v]"));
  each(aa_aa, in.aa, aa_measures("angle-axis: [t,v] -> q -> [t,v]"));
  each(pairs_q, in.q, [&](int impl, std::size_t i, const double* o) {
    // The chapter's pairs: identity [0, any]; half turn [pi, v], [pi, -v]
    // (either order); general [t, v], [-t, -v] in this order.
    // The kind by the documented bands (docs/API.md), applied to the
    // double input q: the identity when |(x, y, z)| <= 2^-51 |q|, a half
    // turn when |w| <= 2^-50 |q|.
    const RotationRef& r = refs[i];
    const double* qi = &in.q[4 * i];
    const double qn = std::sqrt(qi[0] * qi[0] + qi[1] * qi[1] + qi[2] * qi[2] + qi[3] * qi[3]);
    const double un = std::sqrt(qi[1] * qi[1] + qi[2] * qi[2] + qi[3] * qi[3]);
    const int kind = un <= 0x1p-51 * qn ? 0 : std::abs(qi[0]) <= 0x1p-50 * qn ? 1 : 2;
    const bool kind_ok = std::lround(o[0]) == kind && std::lround(o[1]) == (kind == 0 ? 1 : 2);
    add("angle-axis pairs: q", "wrong kind or count", 0.0, impl, kind_ok ? 0.0 : 1.0);
    if (!kind_ok) return;
    double angle = 0, axis = 0;
    for (int k = 0; k < (kind == 0 ? 1 : 2); ++k) {
      const double* p = o + 2 + 4 * k;
      // Within the bands the pair's angle is the special case's, 0 or pi.
      const quad t = kind == 0 ? quad(0) : kind == 1 ? pi_q : k == 1 ? -r.theta : r.theta;
      Vec v = r.axis;
      if (kind == 2 && k == 1) v = {-v[0], -v[1], -v[2]};
      if (kind == 1) {  // either sign, as long as the two pairs differ
        quad dot = 0;
        for (int j = 0; j < 3; ++j) dot += p[1 + j] * v[j];
        if (dot < 0) v = {-v[0], -v[1], -v[2]};
      }
      PairError e{std::abs(to_d(quad(p[0]) - t)) / eps, 0.0};
      if (kind != 0) {
        quad d2 = 0;
        for (int j = 0; j < 3; ++j) d2 += (quad(p[1 + j]) - v[j]) * (quad(p[1 + j]) - v[j]);
        e.axis = to_d(sqrtq(d2)) / eps;
      }
      angle = std::max(angle, e.angle);
      axis = std::max(axis, e.axis);
    }
    if (kind == 1 && (o[3] * o[7] + o[4] * o[8] + o[5] * o[9]) > 0) axis = INFINITY;  // same axis twice
    add("angle-axis pairs: q", "angle", 4.0, impl, angle);
    if (kind == 0) return;
    if (axis_well_conditioned(r.theta)) add("angle-axis pairs: q", "axis", 8.0, impl, axis);
    else add("angle-axis pairs: q", "axis, theta<1e-6 or >pi-1e-6", none(), impl, axis);
  });
}

// E families: Euler triples, exact doubles, in all 24 conventions.
struct EulerTotals {  // per convention, worst over native and WASM
  double worst[3][3] = {};  // family E1..E3 x {rotation, middle, outer}
};

void evaluate_E(Report& report, Wasm* wasm, int which, const Sequence& s, std::size_t n, Rng& rng,
                EulerTotals& totals) {
  const std::string fam = "E" + std::to_string(which);
  {
    const bool proper = s.axes[0] == s.axes[2];
    std::vector<double> angles, qin, Rin;
    std::vector<Quat> qref;
    std::vector<std::array<Half, 3>> halves;  // of the input angles, to evaluate outputs fast
    angles.reserve(3 * n);
    for (std::size_t i = 0; i < n; ++i) {
      double b = 0;
      const int side = rng.uniform(0.0, 1.0) < 0.5 ? 0 : 1;
      const quad d = which == 2 ? quad(std::pow(10.0, rng.uniform(-16.0, -6.0))) : quad(0);
      if (which == 1) b = proper ? rng.uniform(0.0, M_PI) : rng.uniform(-M_PI / 2, M_PI / 2);
      if (which >= 2) {
        // The singular value (0 or pi; +-pi/2), minus d towards the inside.
        const quad sing = proper ? (side ? pi_q : quad(0)) : (side ? pi_q / 2 : -pi_q / 2);
        b = to_d(side ? sing - d : sing + d);
      }
      const double a[3] = {rng.uniform(-M_PI, M_PI), b, rng.uniform(-M_PI, M_PI)};
      const std::array<Half, 3> h = {half(a[0]), half(a[1]), half(a[2])};
      const Quat q = from_euler(s.axes, s.intrinsic, h.data());
      halves.push_back(h);
      const Mat R = matrix(q);
      angles.insert(angles.end(), a, a + 3);
      for (quad x : {q.w, q.x, q.y, q.z}) qin.push_back(to_d(x));
      for (quad x : R) Rin.push_back(to_d(x));
      qref.push_back(q);
    }
    Runner runner{wasm, {}};
    auto add = [&](const char* conv, const char* measure, std::optional<double> target, int impl,
                   double value) {
      report.row(conv, measure, fam, target).stat[impl].add(value);
      if (impl <= 1 && target) {
        const int m = std::string(measure) == "rotation" ? 0 : std::string(measure) == "middle angle" ? 1 : 2;
        double& w = totals.worst[which - 1][m];
        w = std::isnan(value) ? NAN : std::max(w, value);
      }
    };

    runner.run(euler_q, &s, angles, n);
    for (int impl = 0; impl < impls; ++impl)
      for (std::size_t i = 0; i < n; ++i)
        if (const double* o = runner.out(impl, euler_q, i))
          add("Euler -> q (24 conv.)", "rotation", 8.0, impl, rotation_error(qref[i], quat(o)) / eps);

    for (Route route : {q_euler, R_euler}) {
      runner.run(route, &s, route == q_euler ? qin : Rin, n);
      const char* conv = route == q_euler ? "q -> Euler (24 conv.)" : "R -> Euler (24 conv.)";
      for (int impl = 0; impl < impls; ++impl)
        for (std::size_t i = 0; i < n; ++i) {
          const double* o = runner.out(impl, route, i);
          if (!o) continue;
          const double* in = angles.data() + 3 * i;
          const std::array<Half, 3>& h = halves[i];
          const Half hb[3] = {half_near(h[0], in[0], o[0]), half_near(h[1], in[1], o[1]),
                              half_near(h[2], in[2], o[2])};
          const Quat back = from_euler(s.axes, s.intrinsic, hb);
          add(conv, "rotation", 8.0, impl, rotation_error(qref[i], back) / eps);
          if (impl == impl_eigen) continue;  // Eigen's ranges differ: angles not comparable
          const double* a = angles.data() + 3 * i;
          const double b = a[1];
          const double trig = std::max(proper ? std::abs(std::sin(b)) : std::abs(std::cos(b)), eps);
          add(conv, "middle angle", 4.0, impl, std::abs(to_d(quad(o[1]) - a[1])) / eps);
          double outer = 0;
          for (int k : {0, 2}) {
            quad d = qabs(quad(o[k]) - a[k]);
            if (d > pi_q) d = 2 * pi_q - d;  // -pi and pi are one angle
            outer = std::max(outer, to_d(d) * trig / eps);
          }
          if (std::isnan(o[0] + o[2])) outer = NAN;
          add(conv, "outer x max(trig b, eps)", 8.0, impl, outer);
        }
    }
  }
}

// V families: Davenport angles about the tilted axes of davenport_axes_table,
// both orders. V1 generic angles; V2 the middle angle 10^U(-16,-6) from a
// value where n3 (turned) meets +-n1: gimbal lock's neighbourhood. The
// reference composes the three turns in quad about the axes normalised in
// quad (R = R3 R2 R1 extrinsic, R1 R2 R3 intrinsic); q -> Davenport is
// measured as Euler's "rotation" is: its angles composed back in quad.
Quat davenport_q(int set, bool intrinsic, const double a[3]) {
  Quat q[3];
  for (int k = 0; k < 3; ++k) {
    const double* n = davenport_axes_table[set] + 3 * k;
    q[k] = from_angle_axis(quad(a[k]), unit(Vec{n[0], n[1], n[2]}));
  }
  return intrinsic ? multiply(multiply(q[0], q[1]), q[2]) : multiply(multiply(q[2], q[1]), q[0]);
}

void evaluate_V(Report& report, Wasm* wasm, int which, std::size_t n, Rng& rng) {
  const std::string fam = "V" + std::to_string(which);
  for (int set = 0; set < davenport_sets; ++set)
    for (int intrinsic = 0; intrinsic < 2; ++intrinsic) {
      const double* t = davenport_axes_table[set];
      const Vec n1 = unit(Vec{t[0], t[1], t[2]}), n2 = unit(Vec{t[3], t[4], t[5]}), n3 = unit(Vec{t[6], t[7], t[8]});
      const Vec c{n1[1] * n2[2] - n1[2] * n2[1], n1[2] * n2[0] - n1[0] * n2[2], n1[0] * n2[1] - n1[1] * n2[0]};
      const quad lambda = atan2q(n3[0] * c[0] + n3[1] * c[1] + n3[2] * c[2], n3[0] * n1[0] + n3[1] * n1[1] + n3[2] * n1[2]);
      const Sequence s{{set, 0, 0}, intrinsic == 1, "davenport"};
      std::vector<double> angles, qin;
      std::vector<Quat> qref;
      for (std::size_t i = 0; i < n; ++i) {
        double b = rng.uniform(-M_PI, M_PI);
        if (which == 2) {
          const quad d = quad(std::pow(10.0, rng.uniform(-16.0, -6.0)));
          const int k = static_cast<int>(rng.uniform(0.0, 4.0));
          const quad sing = (k & 1 ? -lambda : lambda) + (k & 2 ? pi_q : quad(0));
          b = to_d(rng.uniform(0.0, 1.0) < 0.5 ? sing - d : sing + d);
        }
        const double a[3] = {rng.uniform(-M_PI, M_PI), b, rng.uniform(-M_PI, M_PI)};
        const Quat q = davenport_q(set, intrinsic == 1, a);
        angles.insert(angles.end(), a, a + 3);
        for (quad x : {q.w, q.x, q.y, q.z}) qin.push_back(to_d(x));
        qref.push_back(q);
      }
      Runner runner{wasm, {}};
      auto add = [&](const char* conv, int impl, double value) {
        report.row(conv, "rotation", fam, 8.0).stat[impl].add(value);
      };
      runner.run(dav_q, &s, angles, n);
      for (int impl = 0; impl < impls; ++impl)
        for (std::size_t i = 0; i < n; ++i)
          if (const double* o = runner.out(impl, dav_q, i))
            add("Davenport -> q (tilted axes)", impl, rotation_error(qref[i], quat(o)) / eps);
      runner.run(q_dav, &s, qin, n);
      for (int impl = 0; impl < impls; ++impl)
        for (std::size_t i = 0; i < n; ++i)
          if (const double* o = runner.out(impl, q_dav, i))
            add("q -> Davenport (tilted axes)", impl, rotation_error(qref[i], davenport_q(set, intrinsic == 1, o)) / eps);
    }
}

// K1: keyframe problems of kf_keys random rotations at increasing times
// (steps U(0.1, 2)), evaluated at the first, middle and last key times and
// at kf_times - 3 uniform times. Slerp's reference is its definition in
// quad: q(t) = q_k exp(a log(q_k^-1 q_k+1)), a = (t - t_k)/dt_k. The
// spline's rotation outputs are checked against q_k exp(p_k(t - t_k))
// evaluated in quad from the implementation's own cubic coefficients (the
// coefficients come from an iterated solve, which is compared with SciPy's
// numbers in tests/node/keyframes.test.mjs, not here).
Quat quat_exp(const Vec& r) {
  const quad theta = norm(r);
  if (theta == 0) return {};
  return from_angle_axis(theta, {r[0] / theta, r[1] / theta, r[2] / theta});
}
Vec quat_log(Quat p) {  // the rotation vector of unit p, |r| <= pi
  if (p.w < 0) p = {-p.w, -p.x, -p.y, -p.z};
  const quad v = sqrtq(p.x * p.x + p.y * p.y + p.z * p.z);
  if (v == 0) return {0, 0, 0};
  const quad theta = 2 * atan2q(v, p.w);
  return {theta * p.x / v, theta * p.y / v, theta * p.z / v};
}
Quat unit_q(const double* p) {
  const quad l = sqrtq(quad(p[0]) * p[0] + quad(p[1]) * p[1] + quad(p[2]) * p[2] + quad(p[3]) * p[3]);
  return {p[0] / l, p[1] / l, p[2] / l, p[3] / l};
}

void evaluate_K(Report& report, Wasm* wasm, std::size_t n, Rng& rng) {
  std::vector<double> in;
  in.reserve(kf_input * n);
  for (std::size_t i = 0; i < n; ++i) {
    double times[kf_keys], t[kf_times];
    times[0] = rng.uniform(-1.0, 1.0);
    for (int k = 1; k < kf_keys; ++k) times[k] = times[k - 1] + rng.uniform(0.1, 2.0);
    in.insert(in.end(), times, times + kf_keys);
    for (int k = 0; k < kf_keys; ++k) {
      Quat q{rng.normal(), rng.normal(), rng.normal(), rng.normal()};
      const quad l = sqrtq(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
      for (quad x : {q.w, q.x, q.y, q.z}) in.push_back(to_d(x / l));
    }
    t[0] = times[0], t[1] = times[kf_keys / 2], t[2] = times[kf_keys - 1];
    for (int k = 3; k < kf_times; ++k) t[k] = rng.uniform(times[0], times[kf_keys - 1]);
    in.insert(in.end(), t, t + kf_times);
  }
  Runner runner{wasm, {}};
  for (Route route : {slerp_kf, spline_kf}) {
    runner.run(route, nullptr, in, n);
    for (int impl = 0; impl < impls; ++impl)
      for (std::size_t i = 0; i < n; ++i) {
        const double* o = runner.out(impl, route, i);
        if (!o) continue;
        const double* p = in.data() + kf_input * i;
        const double *times = p, *t = p + 5 * kf_keys;
        for (int j = 0; j < kf_times; ++j) {
          int k = 0;
          while (k + 2 < kf_keys && t[j] >= times[k + 1]) ++k;
          const Quat qk = unit_q(p + kf_keys + 4 * k);
          const quad s = quad(t[j]) - times[k];
          Vec r;
          if (route == slerp_kf) {
            const Quat next = unit_q(p + kf_keys + 4 * (k + 1));
            const Vec rk = quat_log(multiply(Quat{qk.w, -qk.x, -qk.y, -qk.z}, next));
            const quad a = s / (quad(times[k + 1]) - times[k]);
            r = {a * rk[0], a * rk[1], a * rk[2]};
          } else {
            const double* c = o + 4 * kf_times + 9 * k;
            for (int d = 0; d < 3; ++d) r[d] = ((quad(c[d]) * s + c[3 + d]) * s + c[6 + d]) * s;
          }
          const double e = rotation_error(multiply(qk, quat_exp(r)), quat(o + 4 * j)) / eps;
          if (route == slerp_kf) {
            report.row("Slerp.at(t) -> q", "rotation", "K1", 8.0).stat[impl].add(e);
          } else {
            // The cubic's p can be far longer than pi where the keyframes
            // are close and far apart in rotation (large rates): p itself
            // then carries eps |p| of rounding, which no evaluation avoids.
            // The target is on the error in units of max(1, |p|), as
            // Euler's outer angles are judged by their conditioning.
            const double len = std::max(1.0, to_d(norm(r)));
            report.row("RotationSpline.at(t) -> q", "rotation", "K1", none()).stat[impl].add(e);
            report.row("RotationSpline.at(t) -> q", "rotation / max(1, |p|)", "K1", 8.0).stat[impl].add(e / len);
          }
        }
      }
  }
}

// M1: rotations plus N(0, sigma^2) noise per entry, sigma = 10^U(-12, -2).
void evaluate_M(Report& report, Wasm* wasm, std::size_t n, Rng& rng) {
  std::vector<double> M;
  std::vector<Mat> ref;
  std::vector<double> scale;
  for (std::size_t i = 0; i < n; ++i) {
    Quat q{rng.normal(), rng.normal(), rng.normal(), rng.normal()};
    const quad len = sqrtq(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
    q = {q.w / len, q.x / len, q.y / len, q.z / len};
    const Mat R = matrix(q);
    const double sigma = std::pow(10.0, rng.uniform(-12.0, -2.0));
    double m[9];
    for (int k = 0; k < 9; ++k) m[k] = to_d(R[k]) + sigma * rng.normal();
    M.insert(M.end(), m, m + 9);
    ref.push_back(polar(m));
    const Eigen::JacobiSVD<Eigen::Matrix3d> svd(get_R(m));
    scale.push_back(std::max(1.0, svd.singularValues()[0]));  // max(1, ||M||_2)
  }
  auto frobenius = [](const double* R, const Mat& P) {
    quad s = 0;
    for (int k = 0; k < 9; ++k) s += (quad(R[k]) - P[k]) * (quad(R[k]) - P[k]);
    return to_d(sqrtq(s));
  };
  const char* measure = "|R - Procrustes|_F / max(1,|M|_2)";
  Runner runner{wasm, {}};
  runner.run(orthonormal, nullptr, M, n);
  for (int impl = 0; impl < impls; ++impl)
    for (std::size_t i = 0; i < n; ++i)
      if (const double* o = runner.out(impl, orthonormal, i))
        report.row("orthonormalize: M -> R", measure, "M1", 10.0)
            .stat[impl]
            .add(frobenius(o, ref[i]) / (eps * scale[i]));
  // The core's nearest_rotation itself (native), before the quaternion.
  for (std::size_t i = 0; i < n; ++i) {
    Eigen::Matrix3d R;
    double r[9];
    if (rotcalc::nearest_rotation(get_R(M.data() + 9 * i), R) != rotcalc::Status::ok) {
      report.row("nearest_rotation (core)", measure, "M1", 10.0).stat[impl_native].add(NAN);
      continue;
    }
    put_R(R, r);
    report.row("nearest_rotation (core)", measure, "M1", 10.0).stat[impl_native].add(frobenius(r, ref[i]) / (eps * scale[i]));
  }
}

// The reference itself, against the textbook: the quaternion route of
// reference.hpp must agree with Rodrigues' matrix and with products of the
// elementary matrices to quad precision, or the report means nothing.
bool check_reference(Rng& rng) {
  quad worst = 0;
  for (int i = 0; i < 2000; ++i) {
    const RotationRef r = rotation(rng.uniform(0.0, M_PI), rng.direction());
    const Mat a = rodrigues(r.theta, r.axis);
    for (int k = 0; k < 9; ++k) worst = std::max(worst, qabs(a[k] - r.R[k]));
  }
  for (const Sequence& s : all_sequences())
    for (int i = 0; i < 50; ++i) {
      const double a[3] = {rng.uniform(-4, 4), rng.uniform(-4, 4), rng.uniform(-4, 4)};
      const Mat x = matrix(from_euler(s.axes, s.intrinsic, a)), y = euler_matrix(s.axes, s.intrinsic, a);
      for (int k = 0; k < 9; ++k) worst = std::max(worst, qabs(x[k] - y[k]));
    }
  for (int i = 0; i < 2000; ++i) {  // the fast path of the Euler evaluation
    const double a = rng.uniform(-4, 4), b = a + std::ldexp(rng.uniform(-1, 1), -(i % 60));
    const Half near = half_near(half(a), a, b), direct = half(b);
    worst = std::max({worst, qabs(near.s - direct.s), qabs(near.c - direct.c)});
  }
  if (worst > quad(1e-31)) {
    std::fprintf(stderr, "accuracy: the quad reference disagrees with the textbook by %g\n", to_d(worst));
    return false;
  }
  return true;
}

// ---------------------------------------------------------------- print --
std::string fmt(double x) {
  char b[32];
  if (std::isnan(x)) return "NaN";
  if (std::isinf(x)) return "inf";
  if (x == 0) return "0";
  if (x < 1e4) std::snprintf(b, sizeof b, "%.3g", x);
  else std::snprintf(b, sizeof b, "%.2e", x);
  return b;
}

bool print(const Report& report, bool with_wasm) {
  bool all_ok = true;
  std::printf("%-32s %-34s %-3s %8s %6s |%17s |%17s |%17s |%17s | %s\n", "conversion", "measure",
              "fam", "n", "target", "rotcalc native", "rotcalc WASM", "Eigen 3.4", "chapter (literal)", "");
  std::printf("%-32s %-34s %-3s %8s %6s |%8s %8s |%8s %8s |%8s %8s |%8s %8s |\n", "", "", "", "", "",
              "worst", "median", "worst", "median", "worst", "median", "worst", "median");
  // Rows by conversion, then measure (each in order of first appearance),
  // then family.
  std::vector<const Row*> order;
  std::map<std::string, std::size_t> first;
  for (const Row& r : report.rows()) {
    first.emplace(r.conversion, first.size());
    first.emplace(r.conversion + "|" + r.measure, first.size());
    order.push_back(&r);
  }
  std::stable_sort(order.begin(), order.end(), [&](const Row* x, const Row* y) {
    const std::size_t cx = first[x->conversion], cy = first[y->conversion];
    if (cx != cy) return cx < cy;
    const std::size_t mx = first[x->conversion + "|" + x->measure], my = first[y->conversion + "|" + y->measure];
    if (mx != my) return mx < my;
    return x->family < y->family;
  });
  std::string last;
  for (const Row* row : order) {
    const Row& r = *row;
    if (r.conversion != last && !last.empty()) std::printf("\n");
    last = r.conversion;
    std::printf("%-32s %-34s %-3s %8llu %6s |", r.conversion.c_str(), r.measure.c_str(),
                r.family.c_str(), static_cast<unsigned long long>(r.stat[impl_native].count()),
                r.target ? fmt(*r.target).c_str() : "-");
    for (int impl = 0; impl < impls; ++impl) {
      const Stat& s = r.stat[impl];
      std::string worst = fmt(s.worst());
      if (s.nans() > 0) {  // the share of NaN results, e.g. "NaN:12%"
        char b[16];
        std::snprintf(b, sizeof b, "NaN:%.0f%%", std::max(1.0, std::floor(100.0 * s.nans() / s.count())));
        worst = b;
      }
      if (s.count() == 0) std::printf("%8s %8s |", "-", "");
      else std::printf("%8s %8s |", worst.c_str(), fmt(s.median()).c_str());
    }
    std::string verdict;
    if (r.target) {
      for (int impl : {impl_native, impl_wasm}) {
        const Stat& s = r.stat[impl];
        const bool core_only = r.conversion.find("(core)") != std::string::npos;
        if (impl == impl_wasm && (!with_wasm || core_only)) continue;
        if (s.count() == 0 || s.nans() > 0 || !(s.worst() <= *r.target)) {
          verdict += std::string(verdict.empty() ? "" : ", ") + "MISSED (" + impl_names[impl] + ")";
          all_ok = false;
        }
      }
      if (verdict.empty()) verdict = "ok";
    }
    std::printf(" %s\n", verdict.c_str());
  }
  return all_ok;
}

void print_sequences(const std::map<std::string, EulerTotals>& per_sequence) {
  std::printf("\nEuler, per convention: worst of rotcalc native and WASM over Euler -> q, q -> Euler, R -> Euler\n");
  std::printf("(rotation error, middle angle, outer x max(trig b, eps); targets 8, 4, 8)\n");
  std::printf("%-5s | %-26s | %-26s | %-26s\n", "seq", "E1 rot / mid / outer", "E2 rot / mid / outer",
              "E3 rot / mid / outer");
  for (const Sequence& s : all_sequences()) {
    const EulerTotals& t = per_sequence.at(s.name);
    std::printf("%-5s", s.name.c_str());
    for (int f = 0; f < 3; ++f)
      std::printf(" | %8s %8s %8s", fmt(t.worst[f][0]).c_str(), fmt(t.worst[f][1]).c_str(),
                  fmt(t.worst[f][2]).c_str());
    std::printf("\n");
  }
}

int run_report(int argc, char** argv) {
  std::size_t samples = 100000, euler_samples = 0;
  std::uint64_t seed = 20240604;
  unsigned threads = std::max(1u, std::min(4u, std::thread::hardware_concurrency()));
  std::string driver;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "accuracy: %s needs a value\n", a.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--samples") samples = std::stoul(value());
    else if (a == "--euler-samples") euler_samples = std::stoul(value());
    else if (a == "--wasm") driver = value();
    else if (a == "--seed") seed = std::stoull(value());
    else if (a == "--threads") threads = static_cast<unsigned>(std::stoul(value()));
    else {
      std::fprintf(stderr, "usage: %s [--samples N] [--euler-samples N] [--wasm DRIVER.mjs] [--seed S] [--threads T]\n", argv[0]);
      return 2;
    }
  }
  if (euler_samples == 0) euler_samples = samples;
  signal(SIGPIPE, SIG_IGN);

  Rng rng(seed);
  if (!check_reference(rng)) return 2;
  Wasm process;
  if (!driver.empty() && !process.start(driver)) {
    std::fprintf(stderr, "accuracy: cannot start node %s\n", driver.c_str());
    return 2;
  }
  Wasm* wasm = driver.empty() ? nullptr : &process;

  // Independent tasks (a D family, an Euler family in one convention, M1),
  // each with its own generator and partial report, run on a few threads
  // and merged in task order: the report does not depend on the scheduling.
  const std::vector<Sequence> sequences = all_sequences();
  std::vector<std::function<void(Report&, Rng&)>> tasks;
  std::size_t d5 = 0;
  for (int f = 1; f <= 5; ++f)
    tasks.push_back([&, f](Report& r, Rng& g) {
      const std::vector<RotationRef> refs = family_D(f, samples, g);
      if (f == 5) d5 = refs.size();
      evaluate_D(r, wasm, "D" + std::to_string(f), refs);
    });
  std::map<std::string, EulerTotals> per_sequence;
  for (const Sequence& s : sequences) per_sequence[s.name];  // no insertion while threads run
  for (int f = 1; f <= 3; ++f)
    for (const Sequence& s : sequences)
      tasks.push_back([&, f](Report& r, Rng& g) {
        evaluate_E(r, wasm, f, s, euler_samples, g, per_sequence.at(s.name));
      });
  tasks.push_back([&](Report& r, Rng& g) { evaluate_M(r, wasm, samples, g); });
  for (int f = 1; f <= 2; ++f)  // 6 axis sets and orders: samples / 6 each
    tasks.push_back([&, f](Report& r, Rng& g) { evaluate_V(r, wasm, f, std::max<std::size_t>(1, samples / 6), g); });
  tasks.push_back([&](Report& r, Rng& g) { evaluate_K(r, wasm, std::max<std::size_t>(1, samples / kf_times), g); });

  std::vector<Report> partial(tasks.size());
  std::atomic<std::size_t> next{0};
  auto worker = [&] {
    for (std::size_t t; (t = next++) < tasks.size();) {
      Rng g(seed + 7919 * (t + 1));
      tasks[t](partial[t], g);
    }
  };
  std::vector<std::thread> pool;
  for (unsigned k = 0; k < threads; ++k) pool.emplace_back(worker);
  for (std::thread& t : pool) t.join();
  process.stop();
  Report report;
  for (const Report& p : partial) report.merge(p);

  std::printf("rotcalc accuracy report: errors in units of eps = 2^-52 = 2.22e-16, worst and median per family\n");
  std::printf("reference: __float128 (libquadmath) from the textbook definitions (tests/accuracy/reference.hpp)\n");
  std::printf("samples: D1-D4 %zu each, D5 %zu (every exact case), E1-E3 %zu per convention x 24 = %zu, M1 %zu\n",
              samples, d5, euler_samples, 24 * euler_samples, samples);
  std::printf("families: D1 theta~U(0,pi); D2 theta=10^U(-16,-8); D3 pi-theta=10^U(-16,-8); D4 theta=fl(pi);\n"
              "  D5 exact cases; E1 generic triples; E2 middle angle 10^U(-16,-6) from singular; E3 singular\n"
              "  (0, fl(pi), +-fl(pi/2)); M1 rotation + N(0,s^2) noise, s=10^U(-12,-2). Axes uniform on the sphere.\n"
              "  V1 Davenport angles about 3 tilted axis sets, both orders; V2 the middle angle 10^U(-16,-6) from\n"
              "  gimbal lock; K1 keyframe problems (5 keys, 8 times each; the spline against its own cubic in quad,\n"
              "  its target in units of max(1, |p|), p the cubic's rotation vector).\n");
  std::printf("columns: worst and median; NaN:p%% = NaN in p%% of the samples (median of the rest); - = no such routine\n");
  std::printf("WASM: %s\n\n", wasm ? "dist/rotcalc_wasm.mjs through its batch bindings (tests/accuracy/wasm.mjs)"
                                   : "not run (--wasm not given)");
  const bool all_ok = print(report, wasm != nullptr);
  print_sequences(per_sequence);
  std::printf("\n%s\n", all_ok ? "accuracy: every target met (rotcalc native and WASM)"
                               : "accuracy: TARGET MISSED (see MISSED above)");
  return all_ok ? 0 : 1;
}

}  // namespace
}  // namespace accuracy

int main(int argc, char** argv) { return accuracy::run_report(argc, argv); }
