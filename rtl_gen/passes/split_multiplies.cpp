#include "rtl_gen/passes/split_multiplies.hpp"

#include <algorithm>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "rtl_gen/passes/rewrite.hpp"

namespace mppi::rtl {
namespace {

// One piece of an operand: bits [offset, offset + width) of its raw value, the top piece
// carrying the sign. A constant's pieces are constants (zero pieces are left out).
struct Piece {
  int offset = 0;
  Format fmt{};
  std::optional<i128> value;  // constants only
};

std::vector<Piece> pieces(const Graph& g, int x, int bits_per_piece) {
  const Node& n = g.node(x);
  const Format f = n.fmt;
  std::vector<Piece> out;
  if (n.op == Op::kConst) {
    i128 v = n.value;
    for (int off = 0;; off += bits_per_piece) {
      const bool top = v >= -(i128{1} << (bits_per_piece - 1)) && v < (i128{1} << bits_per_piece);
      const i128 c = top ? v : (v & ((i128{1} << bits_per_piece) - 1));
      if (c != 0) out.push_back({off, format_for_range(c, c, f.f - off), c});
      if (top) break;
      v >>= bits_per_piece;  // floor: the rest, c already taken out
    }
    return out;
  }
  const int magnitude = f.w - (f.is_signed ? 1 : 0);
  for (int off = 0; off < std::max(magnitude, 1); off += bits_per_piece) {
    const bool top = off + bits_per_piece >= magnitude;
    const Format pf = top ? Format{f.w - off, f.f - off, f.is_signed, f.cls} : hls::ufix(bits_per_piece, f.f - off);
    out.push_back({off, pf, std::nullopt});
  }
  return out;
}

struct Tile {
  int weight;  // offset_a + offset_b: the tile's place in the product
  std::size_t a, b;  // piece indices
  Format fmt;
};

// The tiles' formats and the adder tree's, or nothing when an Add would be out of the IR's
// limits (checked before anything is emitted).
bool tree_fits(std::vector<Format> f) {
  try {
    while (f.size() > 1) {
      std::vector<Format> next;
      for (std::size_t i = 0; i + 1 < f.size(); i += 2) next.push_back(add_format(f[i], f[i + 1]));
      if (f.size() % 2 != 0) next.push_back(f.back());
      f = std::move(next);
    }
    return true;
  } catch (const std::invalid_argument&) {
    return false;
  }
}

int emit_node(Graph& to, Op op, std::vector<int> ops, const std::string& name, Format fmt = {}, i128 value = 0) {
  Node n;
  n.op = op;
  n.value = value;
  n.name = name;
  n.fmt = fmt;
  n.round = Round::kTrunc;
  n.overflow = Overflow::kWrap;
  return to.clone(n, std::move(ops));
}

}  // namespace

PassStats split_wide_multiplies(Graph& g, const SplitOptions& opt) {
  PassStats st{"split_multiplies", g.size(), 0, 0};
  const auto users = user_lists(g);
  Rewriter rw(g);
  for (const Node& n : g.nodes()) {
    if (n.op != Op::kMul || mul_tiling(g, n.id, opt.model).tiles() == 1 ||
        !value_only_users(g, users[static_cast<std::size_t>(n.id)])) {
      rw.copy(n);
      continue;
    }
    const MulTiling t = mul_tiling(g, n.id, opt.model);
    const int xa = n.operands[static_cast<std::size_t>(t.a_operand)];
    const int xb = n.operands[static_cast<std::size_t>(1 - t.a_operand)];
    const std::vector<Piece> pa = pieces(g, xa, opt.model.dsp_a_bits), pb = pieces(g, xb, opt.model.dsp_b_bits);
    std::vector<Tile> tiles;
    for (std::size_t i = 0; i < pa.size(); ++i)
      for (std::size_t j = 0; j < pb.size(); ++j) tiles.push_back({pa[i].offset + pb[j].offset, i, j, mul_format(pa[i].fmt, pb[j].fmt)});
    // By weight, so that the adder tree adds neighbours (narrower sums).
    std::stable_sort(tiles.begin(), tiles.end(), [](const Tile& x, const Tile& y) { return x.weight < y.weight; });
    std::vector<Format> formats;
    for (const Tile& tile : tiles) formats.push_back(tile.fmt);
    if (tiles.size() < 2 || !tree_fits(formats)) {
      rw.copy(n);
      continue;
    }
    Graph& to = rw.to();
    const auto piece_nodes = [&](int x, const std::vector<Piece>& ps) {
      std::vector<int> ids;
      for (const Piece& p : ps) {
        ids.push_back(p.value ? emit_node(to, Op::kConst, {}, n.name + ".piece", p.fmt, *p.value)
                              : emit_node(to, Op::kResize, {rw.mapped(x)}, n.name + ".piece", p.fmt));
      }
      return ids;
    };
    const std::vector<int> ia = piece_nodes(xa, pa), ib = piece_nodes(xb, pb);
    std::vector<int> sum;
    for (const Tile& tile : tiles) sum.push_back(emit_node(to, Op::kMul, {ia[tile.a], ib[tile.b]}, n.name + ".tile"));
    while (sum.size() > 1) {
      std::vector<int> next;
      for (std::size_t i = 0; i + 1 < sum.size(); i += 2) next.push_back(emit_node(to, Op::kAdd, {sum[i], sum[i + 1]}, n.name + ".tile_add"));
      if (sum.size() % 2 != 0) next.push_back(sum.back());
      sum = std::move(next);
    }
    rw.map(n.id, sum[0]);
    ++st.rewrites;
  }
  g = rw.finish();
  st.after = g.size();
  return st;
}

}  // namespace mppi::rtl
