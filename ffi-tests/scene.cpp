// The reference scene of scene.c through the C header from C++: the handle
// owned by a std::unique_ptr with janus_simulation_free as deleter, arrays in
// std::vector. Prints the same values in the same order.
//
// usage: scene_cpp THREADS
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "janus.h"

namespace {

constexpr int64_t nb = 3;

void check(janus_status s, const char *what) {
    if (s != JANUS_STATUS_OK) {
        throw std::runtime_error(std::string(what) + ": " + janus_status_message(s));
    }
}

struct Free {
    void operator()(janus_simulation *s) const { janus_simulation_free(s); }
};
using Simulation = std::unique_ptr<janus_simulation, Free>;

void print(janus_simulation *sim) {
    std::vector<double> d(6 * nb), s(3 * nb), prev(3 * nb);
    double eh, er, time, pdt;
    int64_t steps, has;
    check(janus_simulation_dynamics(sim, &d[0], &d[nb], &d[2 * nb], &d[3 * nb], &d[4 * nb],
                                    &d[5 * nb], &eh, &er),
          "dynamics");
    check(janus_simulation_get_state(sim, &time, &steps, &s[0], &s[nb], &s[2 * nb], &has, &pdt,
                                     &prev[0], &prev[nb], &prev[2 * nb]),
          "get_state");
    for (double v : d) std::printf("%.17g\n", v);
    std::printf("%.17g\n%.17g\n", eh, er);
    for (double v : s) std::printf("%.17g\n", v);
}

}  // namespace

int main(int argc, char **argv) try {
    if (argc != 2) {
        std::fprintf(stderr, "usage: %s THREADS\n", argv[0]);
        return 2;
    }
    const std::vector<double> x{0.0, 3.0, 1.4}, y{0.0, 0.2, 2.6}, theta{0.3, 2.0, -1.2},
        b{0.0, 0.2, -0.1}, radius(nb, 1.25);
    janus_params params;
    janus_options options;
    params.struct_size = sizeof params;
    check(janus_params_default(&params), "params_default");
    options.struct_size = sizeof options;
    check(janus_options_default(&options), "options_default");
    options.threads = std::atoi(argv[1]);
    options.flow = JANUS_FLOW_SHEAR;
    options.shear_rate = 0.05;
    janus_simulation *raw = nullptr;
    check(janus_simulation_create(&params, &options, nb, x.data(), y.data(), theta.data(),
                                  b.data(), radius.data(), &raw),
          "create");
    Simulation sim(raw);
    print(sim.get());
    for (int k = 0; k < 4; k++) {
        check(janus_simulation_step(sim.get(), 0.01, nullptr), "step");
        print(sim.get());
    }
    return 0;
} catch (const std::exception &e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
}
