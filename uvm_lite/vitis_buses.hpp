// Bus adapters for Vitis-named ports of any model whose ports are plain members (a Verilated
// top: top->a_address0). The agents are templates over these, so there is no virtual call per
// signal per cycle. Ports up to 64 bits.
//
//   mppi::uvm::ApCtrlBus<Vtop> ctrl{top};
//   MPPI_AP_MEMORY_RO_BUS(ABus, a, 0)   // a_address0, a_ce0, a_q0:    ABus<Vtop>{top}
//   MPPI_AP_MEMORY_WO_BUS(CBus, c, 0)   // c_address0, c_ce0, c_we0, c_d0
//   MPPI_AP_MEMORY_RW_BUS(MBus, m, 1)   // m_address1, m_ce1, m_we1, m_d1, m_q1
//   MPPI_SCALAR_IN_BUS(OffsetBus, offset)
//   MPPI_SCALAR_OUT_BUS(JMinBus, j_min) // j_min, j_min_ap_vld
#pragma once

#include <cstdint>

namespace mppi::uvm {

template <class Top>
struct ApCtrlBus {
  Top* top;
  void start(bool v) { top->ap_start = v; }
  bool done() const { return top->ap_done; }
  bool idle() const { return top->ap_idle; }
  bool ready() const { return top->ap_ready; }
};

}  // namespace mppi::uvm

#define MPPI_AP_MEMORY_BUS_COMMON_(port, n)                                       \
  Top* top;                                                                       \
  std::uint64_t address() const { return top->port##_address##n; }               \
  bool ce() const { return top->port##_ce##n; }

#define MPPI_AP_MEMORY_RO_BUS(Name, port, n)                                      \
  template <class Top>                                                            \
  struct Name {                                                                   \
    MPPI_AP_MEMORY_BUS_COMMON_(port, n)                                           \
    bool we() const { return false; }                                             \
    std::uint64_t d() const { return 0; }                                         \
    void q(std::uint64_t v) { top->port##_q##n = v; }                             \
  };

#define MPPI_AP_MEMORY_WO_BUS(Name, port, n)                                      \
  template <class Top>                                                            \
  struct Name {                                                                   \
    static constexpr bool kReadable = false; /* an output array: no q */         \
    MPPI_AP_MEMORY_BUS_COMMON_(port, n)                                           \
    bool we() const { return top->port##_we##n; }                                 \
    std::uint64_t d() const { return top->port##_d##n; }                          \
    void q(std::uint64_t) {}                                                      \
  };

#define MPPI_AP_MEMORY_RW_BUS(Name, port, n)                                      \
  template <class Top>                                                            \
  struct Name {                                                                   \
    MPPI_AP_MEMORY_BUS_COMMON_(port, n)                                           \
    bool we() const { return top->port##_we##n; }                                 \
    std::uint64_t d() const { return top->port##_d##n; }                          \
    void q(std::uint64_t v) { top->port##_q##n = v; }                             \
  };

#define MPPI_SCALAR_IN_BUS(Name, port)                                            \
  template <class Top>                                                            \
  struct Name {                                                                   \
    Top* top;                                                                     \
    void set(std::uint64_t v) { top->port = v; }                                  \
  };

#define MPPI_SCALAR_OUT_BUS(Name, port)                                           \
  template <class Top>                                                            \
  struct Name {                                                                   \
    Top* top;                                                                     \
    std::uint64_t value() const { return top->port; }                             \
    bool vld() const { return top->port##_ap_vld; }                               \
  };
