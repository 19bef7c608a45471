// The accelerator's top-level interface, declared once: the kernel's arguments with their Vitis
// HLS interface modes, from which Vitis (and rtl_gen, for mppi_accel.v) derives the ports. Used
// by the generator's port list (rtl_gen/codegen/accel_ports.cpp), the model plugin's pins and
// copy code (verilator/accel_model.hpp, accel_plugin.cpp) and the testbench's buses
// (apps/testbench/accel_environment.hpp). Depends on nothing, so verilator/ can read it.
//
//   MPPI_ACCEL_ARGUMENTS(X)  X(argument, interface, data width, words)
//   MPPI_ACCEL_PORTS(X)      X(port, direction, role, width): ap_clk, then MPPI_ACCEL_PINS(X)
//   MPPI_ACCEL_PINS(X)       every port but the clock: the block protocol, then each argument's
//
// Interfaces: ap_memory_in (address0, ce0 out, q0 in: a RAM read with latency 1), ap_memory_out
// (address0, ce0, we0, d0 out), scalar_in (the port itself, sampled at ap_start), scalar_out
// (the port and <port>_ap_vld). Widths are rules (Width) evaluated from the kernel's formats and
// N (width_of); rtl_gen/ACCELERATOR.md has the table.
#pragma once

#include <cstdint>
#include <type_traits>

// The kernel's arguments, in port order.
#define MPPI_ACCEL_ARGUMENTS_(X, Y)                \
  X(Y, x0, ap_memory_in, state_word, four)         \
  X(Y, u_in, ap_memory_in, control, two_n)         \
  X(Y, xref, ap_memory_in, state_word, four_n)     \
  X(Y, u_out, ap_memory_out, control, two_n)       \
  X(Y, seed, scalar_in, word32, one)               \
  X(Y, step, scalar_in, word32, one)               \
  X(Y, j_min, scalar_out, cost, one)               \
  X(Y, weight_sum, scalar_out, weight_sum, one)    \
  X(Y, health, scalar_out, health, one)            \
  X(Y, u0_steer, scalar_out, control, one)         \
  X(Y, u0_accel, scalar_out, control, one)

#define MPPI_ACCEL_CALL_(X, arg, interface, width, words) X(arg, interface, width, words)
#define MPPI_ACCEL_ARGUMENTS(X) MPPI_ACCEL_ARGUMENTS_(MPPI_ACCEL_CALL_, X)

// The ports Vitis derives from one argument.
#define MPPI_ACCEL_PORTS_OF_(X, arg, interface, width, words) MPPI_ACCEL_PORTS_##interface(X, arg, width, words)
#define MPPI_ACCEL_PORTS_ap_memory_in(X, arg, width, words) \
  X(arg##_address0, out, address, address_##words) X(arg##_ce0, out, ce, one) X(arg##_q0, in, q, width)
#define MPPI_ACCEL_PORTS_ap_memory_out(X, arg, width, words)                                               \
  X(arg##_address0, out, address, address_##words) X(arg##_ce0, out, ce, one) X(arg##_we0, out, we, one) \
  X(arg##_d0, out, d, width)
#define MPPI_ACCEL_PORTS_scalar_in(X, arg, width, words) X(arg, in, scalar_in, width)
#define MPPI_ACCEL_PORTS_scalar_out(X, arg, width, words) X(arg, out, scalar_out, width) X(arg##_ap_vld, out, ap_vld, one)

// ap_ctrl_hs, then the arguments' ports.
#define MPPI_ACCEL_PINS(X)                                                                           \
  X(ap_rst, in, reset, one) X(ap_start, in, start, one) X(ap_done, out, done, one)                   \
  X(ap_idle, out, idle, one) X(ap_ready, out, ready, one) MPPI_ACCEL_ARGUMENTS_(MPPI_ACCEL_PORTS_OF_, X)
#define MPPI_ACCEL_PORTS(X) X(ap_clk, in, clock, one) MPPI_ACCEL_PINS(X)

// MPPI_ACCEL_IF_in(code) / MPPI_ACCEL_IF_out(code): `code` for one direction only, e.g.
//   #define COPY_IN(name, dir, role, width) MPPI_ACCEL_IF_##dir##_IN(t.name = pins.name;)
#define MPPI_ACCEL_IF_in_IN(...) __VA_ARGS__
#define MPPI_ACCEL_IF_out_IN(...)
#define MPPI_ACCEL_IF_in_OUT(...)
#define MPPI_ACCEL_IF_out_OUT(...) __VA_ARGS__

namespace mppi::hls::accel {

enum class Interface : std::uint8_t { ap_memory_in, ap_memory_out, scalar_in, scalar_out };
enum class Dir : std::uint8_t { in, out };
enum class Role : std::uint8_t {
  clock, reset, start, done, idle, ready,  // ap_ctrl_hs
  address, ce, we, d, q,                   // ap_memory
  scalar_in, scalar_out, ap_vld,           // scalars
};
// Width rules. state_word: the widest of the state formats (pos, yaw, vel; each word of x0 and
// xref is sign-extended to it); address_<words>: the bits addressing 4, 2N or 4N words.
enum class Width : std::uint8_t {
  one, word32, state_word, control, cost, weight_sum, health, address_four, address_two_n, address_four_n,
};

struct Argument {
  const char* name;
  Interface interface;
  Width width;
};
inline constexpr Argument kArguments[] = {
#define MPPI_ACCEL_ARGUMENT_(arg, interface, width, words) {#arg, Interface::interface, Width::width},
    MPPI_ACCEL_ARGUMENTS(MPPI_ACCEL_ARGUMENT_)
#undef MPPI_ACCEL_ARGUMENT_
};

struct Port {
  const char* name;
  Dir dir;
  Role role;
  Width width;
};
inline constexpr Port kPorts[] = {
#define MPPI_ACCEL_PORT_(name, dir, role, width) {#name, Dir::dir, Role::role, Width::width},
    MPPI_ACCEL_PORTS(MPPI_ACCEL_PORT_)
#undef MPPI_ACCEL_PORT_
};

// The widths the rules need, from the kernel's formats (rtl_gen fills them from hls::KernelFormats).
struct Widths {
  int state_word = 0, control = 0, cost = 0, weight_sum = 0, health = 0;
  int N = 0;  // horizon steps
};

// Bits of an unsigned counter holding 0 .. max (at least 1).
constexpr int bits_for(long long max) {
  int b = 1;
  while ((1LL << b) <= max) ++b;
  return b;
}

constexpr int width_of(Width w, const Widths& f) {
  switch (w) {
    case Width::one: return 1;
    case Width::word32: return 32;
    case Width::state_word: return f.state_word;
    case Width::control: return f.control;
    case Width::cost: return f.cost;
    case Width::weight_sum: return f.weight_sum;
    case Width::health: return f.health;
    case Width::address_four: return bits_for(4 - 1);
    case Width::address_two_n: return bits_for(2LL * f.N - 1);
    case Width::address_four_n: return bits_for(4LL * f.N - 1);
  }
  return 0;
}

// A testbench pin: one bit as bool, wider ports as 64-bit words (every port here fits).
template <Width W>
using PinType = std::conditional_t<W == Width::one, bool, std::uint64_t>;
// Before the first cycle: reset asserted, everything else 0.
constexpr int pin_initial(Role r) { return r == Role::reset ? 1 : 0; }

}  // namespace mppi::hls::accel
