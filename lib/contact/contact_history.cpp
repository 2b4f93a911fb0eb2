// ridgedem/contact/contact_history.cpp — sorted merge of contact records with new candidate pairs.
#include "contact/contact_history.hpp"

#include <algorithm>

namespace ridgedem::contact {

void ContactHistory::merge(const std::vector<std::uint64_t>& keys) {
  scratch_.clear();
  scratch_.reserve(keys.size());
  std::size_t r = 0;
  for (const std::uint64_t k : keys) {
    while (r < records_.size() && records_[r].key < k) ++r;  // dropped pair: its AABBs are apart, V = 0
    if (r < records_.size() && records_[r].key == k) {
      scratch_.push_back(records_[r]);
    } else {
      ContactRecord c;
      c.key = k;
      scratch_.push_back(c);
    }
  }
  records_.swap(scratch_);
}

const ContactRecord* ContactHistory::find(std::int32_t i, std::int32_t j) const {
  const std::uint64_t k = pair_key(i, j);
  auto it = std::lower_bound(records_.begin(), records_.end(), k,
                             [](const ContactRecord& c, std::uint64_t key) { return c.key < key; });
  return (it != records_.end() && it->key == k) ? &*it : nullptr;
}

}  // namespace ridgedem::contact
