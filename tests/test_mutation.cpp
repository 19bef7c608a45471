// The mutant generator (mutation/mutation.hpp): on hand-built trees of the datapath emitter's and
// the top level's shapes, each kind's exact rewrite; on the generated paper design, every kind and
// stage present, a deterministic choice per seed, each mutant one changed line of one file,
// unique signatures, rejected sites replaced.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "mutation/mutation.hpp"
#include "tests/common/scratch_dir.hpp"

using namespace mppi::rtl;
namespace fs = std::filesystem;

namespace {

using mppi::testing_support::scratch_dir;

void write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

// A few lines of each shape the generators emit.
const char* kDatapath = R"(module weight (
  input wire clk,
  input wire in_valid,
  input wire [7:0] a,
  output wire out_valid,
  output wire [4:0] e
);
  reg [2:1] valid_d;
  assign out_valid = valid_d[2];
  wire signed [7:0] weight_a_n0 = $signed(a);  // stage 0, input, s8.0
  wire signed [7:0] weight_const_n1 = 8'sh13;  // stage 0, const, s8.4
  wire signed [8:0] weight_add_n2 = 9'(weight_a_n0) + 9'(weight_const_n1);  // stage 0, add, s9.4
  wire signed [7:0] weight_resize_n3 = (weight_add_n2 > 9'sh7f) ? 8'sh7f : (weight_add_n2 < 9'sh180) ? 8'sh80 : 8'(weight_add_n2);  // stage 0, resize, s8.4
  reg signed [7:0] weight_resize_n3_d1;
  reg signed [7:0] weight_resize_n3_d2;
  always @(posedge clk) begin
    weight_resize_n3_d1 <= weight_resize_n3;
    weight_resize_n3_d2 <= weight_resize_n3_d1;
  end
  wire weight_lt_n4 = weight_resize_n3_d2 < weight_const_n1;  // stage 2, lt, u1.0
  wire signed [7:0] weight_min_n5 = (weight_const_n1 < weight_resize_n3_d2) ? weight_const_n1 : weight_resize_n3_d2;  // stage 2, min, s8.4
  assign e = weight_min_n5[4:0] ^ {4'd0, weight_lt_n4};
endmodule
)";

// A few items of each shape the top level's emitters build, marked as they mark them.
vast::Module top_tree() {
  using namespace mppi::rtl::vast;
  Module m;
  m.name = "mppi_accel";
  m.ports = {{Direction::kInput, NetKind::kWire, std::nullopt, "ap_clk", {}},
             {Direction::kOutput, NetKind::kWire, bits(5), "u_out_address0", {"address", "u_out_address0", "", -1}}};
  const Expr wi = ref("wi"), state = ref("state");
  Stmt fsm = case_(state, {CaseItem{{ref("S_LOAD")}, {assign(wi, add(wi, dec(6, 1))), if_(eq(wi, dec(6, 31)), {assign(state, ref("S_DONE"))})}, 0},
                           CaseItem{{}, {assign(state, ref("S_IDLE"))}, 0}});
  m.items = {
      localparam(bits(2), {{"S_IDLE", dec(2, 0), false}, {"S_LOAD", dec(2, 1), false}, {"S_DONE", dec(2, 2), true}})
          .with_mark({"fsm states", "state", "", -1}),
      reg("state", bits(2)),
      reg("wi", bits(6)),
      reg("un_rf", bits(19), {32}),
      wire("loading", std::nullopt, land(eq(state, ref("S_LOAD")), lt(wi, dec(6, 32)))).with_mark({"valid", "loading", "", -1}),
      continuous(ref("u_out_address0"), slice(wi, 4, 0)),
      always_ff("ap_clk", {block({std::move(fsm).with_mark({"fsm", "state", "", -1})})}),
      wire("word", bits(19), ternary(ref("loading"), index(ref("un_rf"), slice(wi, 4, 0)), dec(19, 0))),
      instance("weight", "l0_weight",
               {{"clk", ref("ap_clk")},
                {"in_valid", ref("loading").with_mark({"valid", "l0_weight.in_valid", "", -1})},
                {"a", slice(ref("word"), 7, 0)},
                {"out_valid", ref("w_valid")},
                {"e", ref("w_e")}}),
  };
  return m;
}

// kDatapath as the emitter's tree: the node wires and register copies marked as
// verilog_emitter.hpp marks them (the datapath sites are found in the tree).
vast::Module datapath_tree() {
  using namespace mppi::rtl::vast;
  const auto node = [](std::string name, int width, bool is_signed, Expr e, std::string op, int stage, std::string fmt) {
    Item d = wire(name, width > 1 ? std::optional<Range>(bits(width)) : std::nullopt, std::move(e));
    d.is_signed = is_signed;
    return std::move(d).with_comment("stage " + std::to_string(stage) + ", " + op + ", " + fmt).with_mark({"node", name, op, stage});
  };
  const auto sreg = [](std::string name) {
    Item r = reg(std::move(name), bits(8));
    r.is_signed = true;
    return r;
  };
  const auto slit = [](int w, u128 v) { return literal(w, v, 'h', true); };
  Module m;
  m.name = "weight";
  m.ports = {{Direction::kInput, NetKind::kWire, std::nullopt, "clk", {}},
             {Direction::kInput, NetKind::kWire, std::nullopt, "in_valid", {}},
             {Direction::kInput, NetKind::kWire, bits(8), "a", {}},
             {Direction::kOutput, NetKind::kWire, std::nullopt, "out_valid", {}},
             {Direction::kOutput, NetKind::kWire, bits(5), "e", {}}};
  const Expr n2 = ref("weight_add_n2"), n3 = ref("weight_resize_n3"), c1 = ref("weight_const_n1");
  const Expr d1 = ref("weight_resize_n3_d1"), d2 = ref("weight_resize_n3_d2");
  m.items = {
      reg("valid_d", Range{2, 1}),
      continuous(ref("out_valid"), index(ref("valid_d"), 2)).with_mark({"valid", "out_valid", "", 2}),
      node("weight_a_n0", 8, true, signed_(ref("a")), "input", 0, "s8.0"),
      node("weight_const_n1", 8, true, slit(8, 0x13), "const", 0, "s8.4"),
      node("weight_add_n2", 9, true, binary(cast(9, ref("weight_a_n0")), "+", cast(9, c1)), "add", 0, "s9.4"),
      node("weight_resize_n3", 8, true,
           ternary(paren(binary(n2, ">", slit(9, 0x7f))), slit(8, 0x7f),
                   ternary(paren(binary(n2, "<", slit(9, 0x180))), slit(8, 0x80), cast(8, n2))),
           "resize", 0, "s8.4"),
      sreg("weight_resize_n3_d1"),
      sreg("weight_resize_n3_d2"),
      always_ff("clk", {block({assign(d1, n3).with_mark({"register", "weight_resize_n3", "", 1}),
                               assign(d2, d1).with_mark({"register", "weight_resize_n3", "", 2})})}),
      node("weight_lt_n4", 1, false, binary(d2, "<", c1), "lt", 2, "u1.0"),
      node("weight_min_n5", 8, true, ternary(paren(binary(c1, "<", d2)), c1, d2), "min", 2, "s8.4"),
      continuous(ref("e"), binary(slice(ref("weight_min_n5"), 4, 0), "^", concat({dec(4, 0), ref("weight_lt_n4")}))),
  };
  return m;
}

VerilogDesign small_design() {
  const fs::path d = scratch_dir("small");
  write(d / "mppi_accel.v", vast::print(top_tree()));
  write(d / "weight.v", kDatapath);
  write(d / "mppi_accel_small_info.h", "struct mppi_accel_small_info {};\n");
  VerilogDesign r = load_verilog_design(d);
  for (auto& f : r.files)
    f = f.name == "weight.v" ? tree_file("weight.v", datapath_tree()) : tree_file("mppi_accel.v", top_tree());
  return r;
}

const MutationSite* find(const std::vector<MutationSite>& sites, const std::string& signature_prefix) {
  for (const auto& s : sites)
    if (s.signature.rfind(signature_prefix, 0) == 0) return &s;
  return nullptr;
}

std::string trimmed(const std::string& s) { return s.substr(s.find_first_not_of(' ')); }

// The mutated line of the first site whose signature starts with `prefix`, trimmed.
std::string mutated(const std::vector<MutationSite>& sites, const std::string& prefix) {
  const MutationSite* s = find(sites, prefix);
  return s ? trimmed(s->mutated) : "(no site " + prefix + ")";
}

fs::path paper_dir() { return fs::path(MPPI_RTL_ACCEL_DIR) / "accel_paper"; }

}  // namespace

TEST(Mutation, TheHandBuiltTreePrintsTheDatapathText) {
  EXPECT_EQ(vast::print(datapath_tree()), kDatapath);
}

TEST(Mutation, DatapathRewrites) {
  const std::vector<MutationSite> s = find_mutation_sites(small_design());
  EXPECT_EQ(mutated(s, "weight.v:operator:weight_add_n2"),
            "wire signed [8:0] weight_add_n2 = 9'(weight_a_n0) - 9'(weight_const_n1);  // stage 0, add, s9.4");
  EXPECT_EQ(mutated(s, "weight.v:operator:weight_lt_n4"),
            "wire weight_lt_n4 = weight_resize_n3_d2 > weight_const_n1;  // stage 2, lt, u1.0");
  // 8'sh13 = 0001_0011: the significant bits are 4..0, the window reaches one above.
  EXPECT_EQ(mutated(s, "weight.v:constant:weight_const_n1:bit4"),
            "wire signed [7:0] weight_const_n1 = 8'sh3;  // stage 0, const, s8.4");
  EXPECT_NE(find(s, "weight.v:constant:weight_const_n1:bit5"), nullptr);
  EXPECT_EQ(find(s, "weight.v:constant:weight_const_n1:bit6"), nullptr);
  EXPECT_EQ(mutated(s, "weight.v:saturation:weight_resize_n3"),
            "wire signed [7:0] weight_resize_n3 = 8'(weight_add_n2);  // stage 0, resize, s8.4");
  EXPECT_EQ(mutated(s, "weight.v:saturation:weight_min_n5:clamp"),
            "wire signed [7:0] weight_min_n5 = weight_resize_n3_d2;  // stage 2, min, s8.4");
  EXPECT_EQ(mutated(s, "weight.v:pipeline:weight_lt_n4:weight_resize_n3_d2:early"),
            "wire weight_lt_n4 = weight_resize_n3_d1 < weight_const_n1;  // stage 2, lt, u1.0");
  // Every read of the operand moves: the node reads one register, not one per use.
  EXPECT_EQ(mutated(s, "weight.v:pipeline:weight_min_n5:weight_resize_n3_d2:early"),
            "wire signed [7:0] weight_min_n5 = (weight_const_n1 < weight_resize_n3_d1) ? weight_const_n1 : "
            "weight_resize_n3_d1;  // stage 2, min, s8.4");
  EXPECT_EQ(mutated(s, "weight.v:pipeline:weight_resize_n3_d2:dropped"),
            "weight_resize_n3_d2 <= weight_resize_n3;");
  EXPECT_EQ(mutated(s, "weight.v:pipeline:out_valid:ahead"), "assign out_valid = valid_d[1];");
  EXPECT_EQ(mutated(s, "weight.v:valid:out_valid=1'b1"), "assign out_valid = 1'b1;");
  for (const auto& m : s) {
    if (m.file == "weight.v") {
      EXPECT_EQ(m.stage, 3) << m.signature;
    }
  }
  // Inputs are not mutated (a different input is not a fault of the design).
  for (const auto& m : s) EXPECT_EQ(m.signature.find("weight_a_n0:"), std::string::npos) << m.signature;
}

TEST(Mutation, TopLevelRewrites) {
  const std::vector<MutationSite> s = find_mutation_sites(small_design());
  EXPECT_EQ(mutated(s, "mppi_accel.v:address:u_out_address0+1"), "assign u_out_address0 = wi[4:0] + 5'd1;");
  EXPECT_EQ(mutated(s, "mppi_accel.v:address:un_rf[wi[4:0]]"),
            "wire [18:0] word = loading ? un_rf[wi[4:0] + 5'd1] : 19'd0;");
  EXPECT_EQ(mutated(s, "mppi_accel.v:fsm:next:S_DONE->S_IDLE"), "if (wi == 6'd31) state <= S_IDLE;");
  EXPECT_EQ(mutated(s, "mppi_accel.v:valid:loading=1'b1"), "wire loading = 1'b1;");
  EXPECT_EQ(mutated(s, "mppi_accel.v:valid:l0_weight.in_valid=1'b0"),
            "weight l0_weight (.clk(ap_clk), .in_valid(1'b0), .a(word[7:0]), .out_valid(w_valid), .e(w_e));");
  EXPECT_EQ(mutated(s, "mppi_accel.v:operator:wi:+->-"), "wi <= wi - 6'd1;");
  std::set<std::string> fsm;
  for (const auto& m : s)
    if (m.kind == MutationKind::kFsm) fsm.insert(trimmed(m.mutated));
  EXPECT_TRUE(fsm.count("if (wi == 6'd30) state <= S_DONE;"));
  EXPECT_TRUE(fsm.count("if (wi == 6'd32) state <= S_DONE;"));
  EXPECT_TRUE(fsm.count("wi <= wi + 6'd2;"));
  EXPECT_TRUE(fsm.count("default: state <= S_LOAD;"));
}

TEST(Mutation, RejectsADirectoryWithoutTheTopLevel) {
  const fs::path d = scratch_dir("empty");
  write(d / "weight.v", kDatapath);
  EXPECT_THROW(load_verilog_design(d), std::runtime_error);
}

TEST(Mutation, DatapathsNeedTheGeneratorsTrees) {
  // Without a tree a datapath module has no sites to find; with an info header but files the
  // generator did not write, attach_trees refuses.
  const fs::path d = scratch_dir("foreign");
  write(d / "mppi_accel.v", vast::print(top_tree()));
  write(d / "weight.v", kDatapath);
  EXPECT_THROW(find_mutation_sites(load_verilog_design(d)), std::invalid_argument);
  EXPECT_THROW(load_generated_design(d), std::runtime_error);  // no info header
  write(d / "mppi_accel_x_info.h", "static constexpr int kK = 64, kN = 8, kP = 2, kG = 32;\nstatic constexpr double kClockMhz = 200;\n");
  EXPECT_THROW(load_generated_design(d), std::runtime_error);  // weight.v is not the generator's
}

// The generated paper design with its trees, built once.
const VerilogDesign& paper_design() {
  static const VerilogDesign d = load_generated_design(paper_dir());
  return d;
}

TEST(Mutation, PaperDesignHasEveryKindInEveryStage) {
  const VerilogDesign& d = paper_design();
  const std::vector<MutationSite> sites = find_mutation_sites(d);
  std::map<MutationKind, std::set<int>> stages;
  std::set<std::string> signatures;
  for (const auto& s : sites) {
    stages[s.kind].insert(s.stage);
    EXPECT_TRUE(signatures.insert(s.signature).second) << "duplicate " << s.signature;
  }
  // The structural kinds reach every stage; the protocol kinds live where their logic is.
  const std::map<MutationKind, std::set<int>> expected = {
      {MutationKind::kTiming, {2, 4}},          {MutationKind::kHandshake, {2, 4}},
      {MutationKind::kReset, {1, 2, 3, 4}},     {MutationKind::kSignedness, {2, 3, 4}},
      {MutationKind::kWidth, {1, 2, 3, 4}},     {MutationKind::kCorner, {1}}};
  for (const MutationKind k : kAllMutationKinds) {
    const auto e = expected.find(k);
    const std::set<int> all_stages = {1, 2, 3, 4};
    EXPECT_EQ(stages[k], e == expected.end() ? all_stages : e->second) << kind_name(k);
  }
  const MutantSelection sel = select_mutants(sites, 60, 1);
  ASSERT_EQ(sel.mutants.size(), 60u);
  std::map<MutationKind, int> per_kind;
  std::map<int, int> per_stage;
  for (const auto& m : sel.mutants) ++per_kind[m.kind], ++per_stage[m.stage];
  for (const MutationKind k : kAllMutationKinds) EXPECT_GE(per_kind[k], 4) << kind_name(k);
  for (int st = 1; st <= 4; ++st) EXPECT_GE(per_stage[st], 12) << "stage " << st;
}

// The protocol, reset, signedness, width and corner kinds on the generated paper design: each
// site's exact line.
TEST(Mutation, ProtocolKindsOnThePaperDesign) {
  const std::vector<MutationSite> s = find_mutation_sites(paper_design());
  EXPECT_EQ(mutated(s, "mppi_accel.v:timing:j_min_ap_vld:also_S_WRITE"), "assign j_min_ap_vld = (ap_done) || state == S_WRITE;");
  EXPECT_EQ(mutated(s, "mppi_accel.v:timing:u_out_ce0:also_idle"),
            "assign u_out_ce0 = (state == S_TAIL && word_out_valid && tw >= 5'd2 || state == S_WRITE) || ap_idle;");
  EXPECT_EQ(mutated(s, "mppi_accel.v:timing:u_out_ce0:also_S_TREE"),
            "assign u_out_ce0 = (state == S_TAIL && word_out_valid && tw >= 5'd2 || state == S_WRITE) || state == S_TREE;");
  EXPECT_EQ(find(s, "mppi_accel.v:timing:u_out_we0:"), nullptr) << "we0 alone writes nothing";
  EXPECT_EQ(find(s, "mppi_accel.v:timing:x0_ce0:also_idle"), nullptr) << "the same as also_S_IDLE";
  EXPECT_EQ(find(s, "mppi_accel.v:handshake:ap_idle:low_at_start"), nullptr)
      << "ap_idle low with ap_start is Vitis HLS's own ap_idle: legal ap_ctrl_hs, not a fault";
  EXPECT_EQ(mutated(s, "mppi_accel.v:handshake:if:ap_start=1'b1"), "S_IDLE: if (1'b1) begin");
  EXPECT_EQ(mutated(s, "mppi_accel.v:handshake:next:S_IDLE->ap_start?S_LOAD"),
            "default: state <= ap_start ? S_LOAD : S_IDLE;  // S_DONE: ap_done for one cycle");
  EXPECT_EQ(mutated(s, "mppi_accel.v:reset:restart:jmin_any:dropped"), "if (state == S_LOAD) jmin_any <= jmin_any;");
  EXPECT_EQ(mutated(s, "mppi_accel.v:reset:reset:start_d:dropped"),
            "always @(posedge ap_clk) start_d <= {start_d[91:1], roll_start};");
  EXPECT_EQ(mutated(s, "tail.v:reset:valid_d:reset:dropped"), "if (rst) valid_d <= valid_d;");
  EXPECT_EQ(find(s, "mppi_accel.v:reset:reset:sl_j:dropped"), nullptr) << "sl_j is cleared again at each start";
  EXPECT_NE(find(s, "mppi_accel.v:reset:restart:sl_j:dropped"), nullptr);
  EXPECT_EQ(find(s, "mppi_accel.v:reset:reset:state:dropped"), nullptr) << "the state's reset is the FSM's";
  EXPECT_EQ(mutated(s, "mppi_accel.v:signedness:cmin_1_0:unsigned<"),
            "wire [31:0] cmin_1_0 = l1_cost_next < l0_cost_next ? l1_cost_next : l0_cost_next;");
  EXPECT_EQ(mutated(s, "rollout.v:signedness:rollout_lt_n22:unsigned"),
            "wire rollout_lt_n22 = {rollout_resize_n20} < {rollout_const_n18};  // stage 0, lt, u1.0");
  // A CORDIC rotation (an add_sub): fixed to one direction, or turned round.
  const std::string rotation = "wire [24:0] rollout_cordic_sincos_add_sub_n60 = rollout_cordic_sincos_resize_n51 + ";
  const std::string rotation_end = ";  // stage 2, add_sub, s26.24, low 25 bits";
  EXPECT_EQ(mutated(s, "rollout.v:operator:rollout_cordic_sincos_add_sub_n60:always_add"),
            rotation + "(rollout_cordic_sincos_const_n54 ^ {25{1'b0}}) + {24'h0, 1'b0}" + rotation_end);
  EXPECT_EQ(mutated(s, "rollout.v:operator:rollout_cordic_sincos_add_sub_n60:always_sub"),
            rotation + "(rollout_cordic_sincos_const_n54 ^ {25{1'b1}}) + {24'h0, 1'b1}" + rotation_end);
  EXPECT_EQ(mutated(s, "rollout.v:operator:rollout_cordic_sincos_add_sub_n60:inverted"),
            rotation + "(rollout_cordic_sincos_const_n54 ^ {25{rollout_cordic_sincos_lt_n52}}) + {24'h0, rollout_cordic_sincos_lt_n52}" +
                rotation_end);
  EXPECT_EQ(mutated(s, "mppi_accel.v:width:input:step_r:narrow"), "step_r <= step[30:0];");
  EXPECT_EQ(mutated(s, "mppi_accel.v:width:accumulator:S_all:narrow"),
            "if (state == S_TREE) S_all <= 21'(l0_S + l1_S + l2_S + l3_S);");
  EXPECT_EQ(mutated(s, "mppi_accel.v:width:accumulator:l0_S_0:narrow"),
            "else if (l0_e_valid_0) l0_S_0 <= 18'(l0_S_0 + {15'd0, l0_e_0});");
  EXPECT_EQ(find(s, "mppi_accel.v:width:accumulator:l0_acc_0:"), nullptr) << "the weighted noise sums never overflow";
  EXPECT_EQ(find(s, "rollout.v:corner:rollout_lt_n22:"), nullptr) << "a clamp's boundary (the steering limit): the same either way";
  EXPECT_EQ(mutated(s, "seed.v:corner:seed_le_n93:boundary"),
            "wire seed_le_n93 = seed_fmix32_1_xor_n90 < seed_const_n92;  // stage 11, le, u1.0");
}

// A weight sum of n terms is narrowed to one bit short of n x 1.0 also when n is not a power of
// two: the odd design (K = 60, P = 4, one reader) sums 15 weights of at most 2^12, < 2^16.
TEST(Mutation, WeightSumNarrowedBelowItsLargestValue) {
  const std::vector<MutationSite> s = find_mutation_sites(load_generated_design(fs::path(MPPI_RTL_ACCEL_DIR) / "accel_odd"));
  const MutationSite* m = find(s, "mppi_accel.v:width:accumulator:l0_S:narrow");
  ASSERT_NE(m, nullptr);
  EXPECT_NE(m->mutated.find("15'("), std::string::npos) << m->mutated;
}

TEST(Mutation, DeterministicPerSeed) {
  const VerilogDesign& d = paper_design();
  const std::vector<MutationSite> sites = find_mutation_sites(d);
  const auto sigs = [&](std::uint64_t seed) {
    std::vector<std::string> r;
    for (const auto& m : select_mutants(sites, 60, seed).mutants) r.push_back(m.signature);
    return r;
  };
  EXPECT_EQ(sigs(1), sigs(1));
  EXPECT_EQ(find_mutation_sites(load_generated_design(paper_dir())).size(), sites.size());
  EXPECT_NE(sigs(1), sigs(2));
}

TEST(Mutation, EachMutantChangesExactlyOneLine) {
  const VerilogDesign& d = paper_design();
  const MutantSelection sel = select_mutants(find_mutation_sites(d), 60, 1);
  const fs::path out = scratch_dir("one_line");
  for (std::size_t i = 0; i < sel.mutants.size(); ++i) {
    const MutationSite& m = sel.mutants[i];
    const fs::path dir = out / mutant_id(i);
    write_mutant(d, m, dir);
    const VerilogDesign w = load_verilog_design(dir);
    ASSERT_EQ(w.files.size(), d.files.size());
    ASSERT_TRUE(fs::exists(dir / d.companions.at(0).filename())) << "the info header, for the latency check";
    int changed = 0;
    for (std::size_t f = 0; f < d.files.size(); ++f) {
      ASSERT_EQ(w.files[f].lines.size(), d.files[f].lines.size()) << m.signature;
      for (std::size_t l = 0; l < d.files[f].lines.size(); ++l)
        if (w.files[f].lines[l] != d.files[f].lines[l]) {
          ++changed;
          EXPECT_EQ(w.files[f].name, m.file);
          EXPECT_EQ(l + 1, m.line);
        }
    }
    EXPECT_EQ(changed, 1) << m.signature;
  }
  fs::remove_all(out);
}

TEST(Mutation, RejectedSitesAreReplacedFromTheSamePool) {
  const VerilogDesign& d = paper_design();
  const std::vector<MutationSite> sites = find_mutation_sites(d);
  int calls = 0;
  const std::size_t count = 3 * std::size(kAllMutationKinds);
  const MutantSelection sel = select_mutants(sites, count, 5, [&](const MutationSite&) { return ++calls % 3 != 0; });
  EXPECT_EQ(sel.mutants.size(), count);
  EXPECT_EQ(sel.discarded.size(), static_cast<std::size_t>(calls) - count);
  std::map<MutationKind, int> per_kind;
  for (const auto& m : sel.mutants) ++per_kind[m.kind];
  for (const MutationKind k : kAllMutationKinds) EXPECT_EQ(per_kind[k], 3) << kind_name(k);
  EXPECT_EQ(mutant_id(7), "m007");
  EXPECT_EQ(mutant_id(1234), "m1234");
}
