// A C++ driver: RAII ownership of a janus handle, a checkpoint taken with
// janus_simulation_get_state and resumed in a second handle, bit for bit.
//
//   c++ -std=c++17 examples/cpp/driver.cpp $(pkg-config --cflags --libs janus) -o driver
#include <cstdio>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "janus.h"

namespace {

void check(janus_status s, const char *what) {
    if (s != JANUS_STATUS_OK) {
        throw std::runtime_error(std::string(what) + ": " + janus_status_message(s));
    }
}

struct Free {
    void operator()(janus_simulation *s) const { janus_simulation_free(s); }
};
using Simulation = std::unique_ptr<janus_simulation, Free>;

// Everything janus_simulation_get_state returns.
struct Checkpoint {
    explicit Checkpoint(size_t nb) : x(nb), y(nb), theta(nb), vx(nb), vy(nb), omega(nb) {}
    double time = 0, previous_dt = 0;
    int64_t steps = 0, has_previous = 0;
    std::vector<double> x, y, theta, vx, vy, omega;
};

Checkpoint save(janus_simulation *sim, size_t nb) {
    Checkpoint c(nb);
    check(janus_simulation_get_state(sim, &c.time, &c.steps, c.x.data(), c.y.data(),
                                     c.theta.data(), &c.has_previous, &c.previous_dt, c.vx.data(),
                                     c.vy.data(), c.omega.data()),
          "get_state");
    return c;
}

Simulation make(const std::vector<double> &x, const std::vector<double> &y) {
    const std::vector<double> theta{0.5, -2.5, 1.0}, b(3, 0.0), radius(3, 1.25);
    janus_params params;
    janus_options options;
    params.struct_size = sizeof params;
    check(janus_params_default(&params), "params");
    options.struct_size = sizeof options;
    check(janus_options_default(&options), "options");
    options.flow = JANUS_FLOW_TAYLOR_GREEN;
    options.taylor_green_amplitude = 0.05;
    janus_simulation *raw = nullptr;
    check(janus_simulation_create(&params, &options, 3, x.data(), y.data(), theta.data(),
                                  b.data(), radius.data(), &raw),
          "create");
    return Simulation(raw);
}

}  // namespace

int main() try {
    const std::vector<double> x{0.0, 2.8, 1.3}, y{0.0, 0.3, 2.6};
    Simulation a = make(x, y), b = make(x, y);
    for (int k = 0; k < 3; k++) check(janus_simulation_step(a.get(), 0.01, nullptr), "step");
    Checkpoint c = save(a.get(), 3);
    check(janus_simulation_set_state(b.get(), c.time, c.steps, c.x.data(), c.y.data(),
                                     c.theta.data(), c.has_previous, c.previous_dt, c.vx.data(),
                                     c.vy.data(), c.omega.data()),
          "set_state");
    for (int k = 0; k < 3; k++) {
        check(janus_simulation_step(a.get(), 0.01, nullptr), "step");
        check(janus_simulation_step(b.get(), 0.01, nullptr), "step");
    }
    Checkpoint ea = save(a.get(), 3), eb = save(b.get(), 3);
    bool same = std::memcmp(ea.x.data(), eb.x.data(), 3 * sizeof(double)) == 0 &&
                std::memcmp(ea.theta.data(), eb.theta.data(), 3 * sizeof(double)) == 0;
    std::printf("t = %.2f ns, x0 = %.15f: %s\n", ea.time, ea.x[0],
                same ? "checkpoint resumed bit for bit" : "checkpoint DIFFERS");
    return same ? 0 : 1;
} catch (const std::exception &e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
}
