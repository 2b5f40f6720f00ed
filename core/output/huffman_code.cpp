#include "core/output/huffman_code.h"

#include <algorithm>
#include <queue>
#include <stdexcept>

namespace openfab::output {
namespace {

// Depth of each leaf of the Huffman tree of `weights` (all > 0).
std::vector<int> huffmanDepths(const std::vector<std::uint64_t>& weights) {
  const std::size_t leaves = weights.size();
  std::vector<int> parent(2 * leaves - 1, -1);
  using Node = std::pair<std::uint64_t, std::size_t>;  // weight, index: ties by index
  std::priority_queue<Node, std::vector<Node>, std::greater<>> queue;
  for (std::size_t i = 0; i < leaves; ++i) queue.push({weights[i], i});
  for (std::size_t next = leaves; queue.size() > 1; ++next) {
    const Node a = queue.top();
    queue.pop();
    const Node b = queue.top();
    queue.pop();
    parent[a.second] = parent[b.second] = int(next);
    queue.push({a.first + b.first, next});
  }
  // Parents are created after their children, so one pass from the root
  // down gives every depth.
  std::vector<int> depth(parent.size(), 0);
  for (std::size_t i = parent.size() - 1; i-- > 0;) depth[i] = depth[parent[i]] + 1;
  depth.resize(leaves);
  return depth;
}

}  // namespace

std::vector<std::uint8_t> huffmanLengths(std::span<const std::uint32_t> frequencies, int maxLength) {
  if (frequencies.size() < 2 || maxLength < 1 || (std::size_t(1) << maxLength) < frequencies.size())
    throw std::invalid_argument("huffmanLengths: the alphabet does not fit the length limit");
  std::vector<std::size_t> used;
  for (std::size_t s = 0; s < frequencies.size(); ++s)
    if (frequencies[s] > 0) used.push_back(s);
  for (std::size_t s = 0; used.size() < 2; ++s)
    if (frequencies[s] == 0) used.insert(std::upper_bound(used.begin(), used.end(), s), s);

  std::vector<std::uint64_t> weights(used.size());
  for (std::size_t i = 0; i < used.size(); ++i) weights[i] = std::max<std::uint64_t>(frequencies[used[i]], 1);
  std::vector<int> depth = huffmanDepths(weights);
  // Too deep: flatten the weights and build again. Halving keeps the order
  // of the weights, and after enough halvings they are all equal, which
  // fits because the alphabet fits in maxLength bits.
  while (*std::max_element(depth.begin(), depth.end()) > maxLength) {
    for (auto& w : weights) w = (w + 1) / 2;
    depth = huffmanDepths(weights);
  }
  std::vector<std::uint8_t> lengths(frequencies.size(), 0);
  for (std::size_t i = 0; i < used.size(); ++i) lengths[used[i]] = static_cast<std::uint8_t>(depth[i]);
  return lengths;
}

std::vector<std::uint32_t> canonicalCodes(std::span<const std::uint8_t> lengths) {
  constexpr int kMaxBits = 15;
  int perLength[kMaxBits + 1] = {};
  for (const auto l : lengths) ++perLength[l];
  perLength[0] = 0;
  std::uint32_t next[kMaxBits + 2] = {};
  for (int bits = 1, code = 0; bits <= kMaxBits; ++bits) {
    code = (code + perLength[bits - 1]) << 1;
    next[bits] = std::uint32_t(code);
  }
  std::vector<std::uint32_t> codes(lengths.size(), 0);
  for (std::size_t s = 0; s < lengths.size(); ++s) {
    const int l = lengths[s];
    if (l == 0) continue;
    const std::uint32_t code = next[l]++;
    std::uint32_t r = 0;
    for (int i = 0; i < l; ++i) r |= ((code >> i) & 1u) << (l - 1 - i);
    codes[s] = r;
  }
  return codes;
}

}  // namespace openfab::output
