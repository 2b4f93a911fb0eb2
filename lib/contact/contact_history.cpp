// ridgedem/contact/contact_history.cpp — sorted merge of contact records with new candidate pairs.
#include "contact/contact_history.hpp"

#include <algorithm>
#include <cstring>

#include "core/error.hpp"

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

namespace {
template <class T>
void put(std::vector<std::uint8_t>& b, const T& v) {
  const auto* p = reinterpret_cast<const std::uint8_t*>(&v);
  b.insert(b.end(), p, p + sizeof(T));
}
void put(std::vector<std::uint8_t>& b, const Vec3& v) {
  for (int a = 0; a < 3; ++a) put(b, v[a]);
}
struct Reader {
  const std::vector<std::uint8_t>& b;
  std::size_t pos;
  template <class T>
  void get(T& v) {
    if (pos + sizeof(T) > b.size()) throw Error("contact: checkpoint history is truncated");
    std::memcpy(&v, b.data() + pos, sizeof(T));
    pos += sizeof(T);
  }
  void get(Vec3& v) {
    for (int a = 0; a < 3; ++a) get(v[a]);
  }
};
// One list of the persistent fields, used by both directions so that they cannot drift apart.
template <class Io, class Rec>
void fields(Io&& io, Rec& r) {
  io(r.key);
  io(r.hint.separating_face);
  io(r.hint.first_cut);
  io(r.touching);
  io(r.v_p);
  io(r.a_ref);
  io(r.f_t);
  io(r.volume);
  io(r.area);
  io(r.f_rest);
  io(r.f_n);
  io(r.k_n);
  io(r.m_eff);
  io(r.stored);
  io(r.w_viscous);
  io(r.w_plastic);
  io(r.w_friction);
}
}  // namespace

void ContactHistory::append_to(std::vector<std::uint8_t>& blob) const {
  put(blob, static_cast<std::uint64_t>(records_.size()));
  for (const ContactRecord& r : records_) fields([&](const auto& v) { put(blob, v); }, r);
}

std::size_t ContactHistory::read_from(const std::vector<std::uint8_t>& blob, std::size_t pos) {
  Reader rd{blob, pos};
  std::uint64_t n = 0;
  rd.get(n);
  if (n > blob.size()) throw Error("contact: checkpoint history is truncated");
  records_.assign(n, ContactRecord{});
  for (ContactRecord& r : records_) fields([&](auto& v) { rd.get(v); }, r);
  for (std::size_t k = 1; k < records_.size(); ++k)
    if (!(records_[k - 1].key < records_[k].key)) throw Error("contact: checkpoint history keys are not sorted");
  return rd.pos;
}

}  // namespace ridgedem::contact
