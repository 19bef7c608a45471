// Sequence<Item>: where a test's transactions come from (UVM's sequence and sequencer in one):
// a vector, a file read item by item, or a generator functor. Items are numbered in order.
#pragma once

#include <cstddef>
#include <fstream>
#include <functional>
#include <istream>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "uvm_lite/sequence_item.hpp"

namespace mppi::uvm {

template <class Item>
class Sequence {
 public:
  using Source = std::function<std::optional<Item>()>;

  explicit Sequence(Source source) : source_(std::move(source)) {}

  static Sequence from_vector(std::vector<Item> items) {
    auto v = std::make_shared<std::vector<Item>>(std::move(items));
    return Sequence([v, i = std::size_t{0}]() mutable -> std::optional<Item> {
      if (i == v->size()) return std::nullopt;
      return (*v)[i++];
    });
  }
  static Sequence from_generator(std::size_t count, std::function<Item(std::size_t)> gen) {
    return Sequence([gen = std::move(gen), count, i = std::size_t{0}]() mutable
                    -> std::optional<Item> {
      if (i == count) return std::nullopt;
      return gen(i++);
    });
  }
  // read_one returns nullopt at the end of the file.
  static Sequence from_file(const std::string& path,
                            std::function<std::optional<Item>(std::istream&)> read_one) {
    auto in = std::make_shared<std::ifstream>(path);
    if (!*in) throw std::runtime_error("Sequence: cannot open " + path);
    return Sequence([in, read_one = std::move(read_one)] { return read_one(*in); });
  }

  std::optional<Item> next() {
    auto item = source_();
    if (item) {
      if constexpr (std::is_base_of_v<SequenceItem, Item>) item->id = issued_;
      ++issued_;
    }
    return item;
  }
  std::size_t issued() const { return issued_; }

 private:
  Source source_;
  std::size_t issued_ = 0;
};

}  // namespace mppi::uvm
