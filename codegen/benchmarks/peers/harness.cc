// One run comparing, on the same inputs, the three benchmark functions as Kirchhoff's generated
// C and Rust, wrenfold's and SymForce's generated C++ (chain-rule and first-order Jacobians)
// and the handwritten version: time per call (the minimum over rounds of interleaved calls)
// and every output, written for compare.py to check against mpmath.
//
// harness INPUTS.txt OUTPUTS.txt ROUNDS: INPUTS has one case per line (`name` then the flat
// storage in hex floats); OUTPUTS gets, per case and implementation, its outputs (flat,
// row-major) in hex floats.
#include <Eigen/Core>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <string>
#include <vector>

extern "C" {
#include "benchmarks_f64.h"
void kirchhoff_rs_quat_interpolation(const double* args, double* q, double* jacobian);
void kirchhoff_rs_imu_integration(const double* args, double* state, double* jacobian);
void kirchhoff_rs_rolling_shutter_camera(const double* args, double* pixel, double* jacobian);
}
#include "handwritten.h"
#include "sf_imu_integration_chain.h"
#include "sf_imu_integration_first_order.h"
#include "sf_quat_interpolation_chain.h"
#include "sf_quat_interpolation_first_order.h"
#include "sf_rolling_shutter_camera_chain.h"
#include "sf_rolling_shutter_camera_first_order.h"
#include "wf_imu_integration.h"
#include "wf_quat_interpolation.h"
#include "wf_rolling_shutter_camera.h"

using V2 = Eigen::Matrix<double, 2, 1>;
using V3 = Eigen::Matrix<double, 3, 1>;
using V4 = Eigen::Matrix<double, 4, 1>;
using V9 = Eigen::Matrix<double, 9, 1>;

template <int N>
Eigen::Matrix<double, N, 1> vec(const double* x) {
  return Eigen::Map<const Eigen::Matrix<double, N, 1>>(x);
}
template <int R, int C>
void put(const Eigen::Matrix<double, R, C>& m, double* out) {
  for (int i = 0; i < R; ++i)
    for (int j = 0; j < C; ++j) out[i * C + j] = m(i, j);
}

// An implementation: prepares its own argument form from the flat storage (outside timing) and
// computes the outputs (timed), then writes them flat (outside timing).
struct Impl {
  std::string name;
  std::function<void*(const double*)> prepare;
  std::function<void(void*)> run;
  std::function<void(void*, double*)> write;
};

// the per-call state of each form: its arguments and its outputs
template <typename Args, typename Out>
struct Slot {
  Args args;
  Out out;
};

struct QuatEigen {
  V4 q0, q1;
  double alpha;
};
struct QuatEigenOut {
  V4 q;
  Eigen::Matrix<double, 3, 6> d;
};
struct Flat9 {
  double x[9];
};
struct Out22 {
  double v[4];
  double d[18];
};

struct ImuEigen {
  V4 r;
  V3 p, v, bg, ba, w, a;
  double dt;
};
struct ImuEigenOut {
  V4 q;
  V3 p, v;
  Eigen::Matrix<double, 9, 21> d;
};
struct Flat23 {
  double x[23];
};
struct Out199 {
  double v[10];
  double d[189];
};

struct CamEigen {
  V4 rwi;
  V3 twi;
  V4 ric;
  V3 tic, w, vel, pw;
  double t;
  V9 cam;
};
struct CamEigenOut {
  V2 pix;
  Eigen::Matrix<double, 2, 21> d;
};
struct Flat33 {
  double x[33];
};
struct Out44 {
  double v[2];
  double d[42];
};

template <typename S>
std::function<void*(const double*)> alloc_flat(size_t n) {
  return [n](const double* x) {
    auto* s = new S();
    std::memcpy(&s->args, x, n * sizeof(double));
    return static_cast<void*>(s);
  };
}

std::vector<Impl> quat_impls() {
  using F = Slot<Flat9, Out22>;
  using C = Slot<benchmarks_f64_quat_args, Out22>;
  using E = Slot<QuatEigen, QuatEigenOut>;
  auto eprep = [](const double* x) {
    auto* s = new E();
    s->args = {vec<4>(x), vec<4>(x + 4), x[8]};
    return static_cast<void*>(s);
  };
  auto ewrite = [](void* p, double* o) {
    auto* s = static_cast<E*>(p);
    put(s->out.q, o);
    put(s->out.d, o + 4);
  };
  auto fwrite = [](void* p, double* o) {
    auto* s = static_cast<F*>(p);
    std::memcpy(o, &s->out, sizeof(Out22));
  };
  auto cwrite = [](void* p, double* o) {
    auto* s = static_cast<C*>(p);
    std::memcpy(o, &s->out, sizeof(Out22));
  };
  return {
      {"kirchhoff C", alloc_flat<C>(9),
       [](void* p) {
         auto* s = static_cast<C*>(p);
         benchmarks_f64_quat_interpolation(&s->args, s->out.v, s->out.d);
       },
       cwrite},
      {"kirchhoff Rust", alloc_flat<F>(9),
       [](void* p) {
         auto* s = static_cast<F*>(p);
         kirchhoff_rs_quat_interpolation(s->args.x, s->out.v, s->out.d);
       },
       fwrite},
      {"wrenfold", eprep,
       [](void* p) {
         auto* s = static_cast<E*>(p);
         wf_gen::quat_interpolation(s->args.q0, s->args.q1, s->args.alpha, s->out.q, s->out.d);
       },
       ewrite},
      {"symforce chain", eprep,
       [](void* p) {
         auto* s = static_cast<E*>(p);
         sym::SfQuatInterpolationChain<double>(s->args.q0, s->args.q1, s->args.alpha, &s->out.q,
                                          &s->out.d);
       },
       ewrite},
      {"symforce first-order", eprep,
       [](void* p) {
         auto* s = static_cast<E*>(p);
         sym::SfQuatInterpolationFirstOrder<double>(s->args.q0, s->args.q1, s->args.alpha, &s->out.q,
                                               &s->out.d);
       },
       ewrite},
      {"handwritten", alloc_flat<F>(9),
       [](void* p) {
         auto* s = static_cast<F*>(p);
         hand::quat_interpolation(s->args.x, s->out.v, s->out.d);
       },
       fwrite},
  };
}

std::vector<Impl> imu_impls() {
  using F = Slot<Flat23, Out199>;
  using C = Slot<benchmarks_f64_imu_args, Out199>;
  using E = Slot<ImuEigen, ImuEigenOut>;
  auto eprep = [](const double* x) {
    auto* s = new E();
    s->args = {vec<4>(x),      vec<3>(x + 4),  vec<3>(x + 7),  vec<3>(x + 10),
               vec<3>(x + 13), vec<3>(x + 16), vec<3>(x + 19), x[22]};
    return static_cast<void*>(s);
  };
  auto ewrite = [](void* p, double* o) {
    auto* s = static_cast<E*>(p);
    put(s->out.q, o);
    put(s->out.p, o + 4);
    put(s->out.v, o + 7);
    put(s->out.d, o + 10);
  };
  auto fwrite = [](void* p, double* o) {
    std::memcpy(o, &static_cast<F*>(p)->out, sizeof(Out199));
  };
  auto cwrite = [](void* p, double* o) {
    std::memcpy(o, &static_cast<C*>(p)->out, sizeof(Out199));
  };
#define IMU_ARGS s->args.r, s->args.p, s->args.v, s->args.bg, s->args.ba, s->args.w, s->args.a, s->args.dt
  return {
      {"kirchhoff C", alloc_flat<C>(23),
       [](void* p) {
         auto* s = static_cast<C*>(p);
         benchmarks_f64_imu_integration(&s->args, s->out.v, s->out.d);
       },
       cwrite},
      {"kirchhoff Rust", alloc_flat<F>(23),
       [](void* p) {
         auto* s = static_cast<F*>(p);
         kirchhoff_rs_imu_integration(s->args.x, s->out.v, s->out.d);
       },
       fwrite},
      {"wrenfold", eprep,
       [](void* p) {
         auto* s = static_cast<E*>(p);
         wf_gen::imu_integration(IMU_ARGS, s->out.q, s->out.p, s->out.v, s->out.d);
       },
       ewrite},
      {"symforce chain", eprep,
       [](void* p) {
         auto* s = static_cast<E*>(p);
         sym::SfImuIntegrationChain<double>(IMU_ARGS, &s->out.q, &s->out.p, &s->out.v, &s->out.d);
       },
       ewrite},
      {"symforce first-order", eprep,
       [](void* p) {
         auto* s = static_cast<E*>(p);
         sym::SfImuIntegrationFirstOrder<double>(IMU_ARGS, &s->out.q, &s->out.p, &s->out.v,
                                            &s->out.d);
       },
       ewrite},
      {"handwritten", alloc_flat<F>(23),
       [](void* p) {
         auto* s = static_cast<F*>(p);
         hand::imu_integration(s->args.x, s->out.v, s->out.d);
       },
       fwrite},
  };
}

std::vector<Impl> camera_impls() {
  using F = Slot<Flat33, Out44>;
  using C = Slot<benchmarks_f64_camera_args, Out44>;
  using E = Slot<CamEigen, CamEigenOut>;
  auto eprep = [](const double* x) {
    auto* s = new E();
    s->args = {vec<4>(x),      vec<3>(x + 4),  vec<4>(x + 7),  vec<3>(x + 11), vec<3>(x + 14),
               vec<3>(x + 17), vec<3>(x + 20), x[23],          vec<9>(x + 24)};
    return static_cast<void*>(s);
  };
  auto ewrite = [](void* p, double* o) {
    auto* s = static_cast<E*>(p);
    put(s->out.pix, o);
    put(s->out.d, o + 2);
  };
  auto fwrite = [](void* p, double* o) {
    std::memcpy(o, &static_cast<F*>(p)->out, sizeof(Out44));
  };
  auto cwrite = [](void* p, double* o) {
    std::memcpy(o, &static_cast<C*>(p)->out, sizeof(Out44));
  };
#define CAM_ARGS                                                                             \
  s->args.rwi, s->args.twi, s->args.ric, s->args.tic, s->args.w, s->args.vel, s->args.pw, \
      s->args.t, s->args.cam
  return {
      {"kirchhoff C", alloc_flat<C>(33),
       [](void* p) {
         auto* s = static_cast<C*>(p);
         benchmarks_f64_rolling_shutter_camera(&s->args, s->out.v, s->out.d);
       },
       cwrite},
      {"kirchhoff Rust", alloc_flat<F>(33),
       [](void* p) {
         auto* s = static_cast<F*>(p);
         kirchhoff_rs_rolling_shutter_camera(s->args.x, s->out.v, s->out.d);
       },
       fwrite},
      {"wrenfold", eprep,
       [](void* p) {
         auto* s = static_cast<E*>(p);
         wf_gen::rolling_shutter_camera(CAM_ARGS, s->out.pix, s->out.d);
       },
       ewrite},
      {"symforce chain", eprep,
       [](void* p) {
         auto* s = static_cast<E*>(p);
         sym::SfRollingShutterCameraChain<double>(CAM_ARGS, &s->out.pix, &s->out.d);
       },
       ewrite},
      {"symforce first-order", eprep,
       [](void* p) {
         auto* s = static_cast<E*>(p);
         sym::SfRollingShutterCameraFirstOrder<double>(CAM_ARGS, &s->out.pix, &s->out.d);
       },
       ewrite},
      {"handwritten", alloc_flat<F>(33),
       [](void* p) {
         auto* s = static_cast<F*>(p);
         hand::rolling_shutter_camera(s->args.x, s->out.v, s->out.d);
       },
       fwrite},
  };
}

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: harness INPUTS OUTPUTS ROUNDS\n");
    return 2;
  }
  const int rounds = std::atoi(argv[3]);
  std::map<std::string, size_t> outputs = {
      {"quat_interpolation", 22}, {"imu_integration", 199}, {"rolling_shutter_camera", 44}};
  std::ifstream in(argv[1]);
  std::string line;
  std::vector<std::pair<std::string, std::vector<double>>> order;
  while (std::getline(in, line)) {
    std::istringstream s(line);
    std::string name, tok;
    s >> name;
    std::vector<double> x;
    while (s >> tok) x.push_back(std::strtod(tok.c_str(), nullptr));
    order.emplace_back(name, x);
  }
  std::map<std::string, std::vector<Impl>> impls = {{"quat_interpolation", quat_impls()},
                                                    {"imu_integration", imu_impls()},
                                                    {"rolling_shutter_camera", camera_impls()}};
  std::FILE* out = std::fopen(argv[2], "w");
  if (!out) return 2;
  // every output of every implementation at every input
  for (auto& [name, x] : order) {
    for (auto& im : impls[name]) {
      void* slot = im.prepare(x.data());
      im.run(slot);
      std::vector<double> o(outputs[name]);
      im.write(slot, o.data());
      std::fprintf(out, "%s\t%s\t", name.c_str(), im.name.c_str());
      for (double v : o) std::fprintf(out, " %a", v);
      std::fprintf(out, "\n");
    }
  }
  std::fclose(out);
  // time per call: each round calls every implementation on every input of the function in
  // turn (interleaved), and the minimum over rounds is kept
  volatile double sink = 0;
  for (auto& [name, list] : impls) {
    std::vector<std::vector<void*>> slots(list.size());
    size_t n = 0;
    for (auto& [fname, x] : order)
      if (fname == name && n < 1000) {
        for (size_t k = 0; k < list.size(); ++k) slots[k].push_back(list[k].prepare(x.data()));
        ++n;
      }
    std::vector<double> best(list.size(), 1e300);
    for (int r = 0; r < rounds; ++r)
      for (size_t k = 0; k < list.size(); ++k) {
        auto t0 = std::chrono::steady_clock::now();
        for (void* s : slots[k]) list[k].run(s);
        auto t1 = std::chrono::steady_clock::now();
        double ns = std::chrono::duration<double, std::nano>(t1 - t0).count() / n;
        if (ns < best[k]) best[k] = ns;
        std::vector<double> o(outputs[name]);
        list[k].write(slots[k][0], o.data());
        sink = sink + o[0];
      }
    for (size_t k = 0; k < list.size(); ++k)
      std::printf("time\t%s\t%s\t%.2f\n", name.c_str(), list[k].name.c_str(), best[k]);
  }
  return sink == 12345.678 ? 1 : 0;
}
