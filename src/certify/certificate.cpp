#include "certificate.h"

#include <algorithm>

namespace hexnode {

void CertificateSet::add(const CertificateBatch& batch) {
    for (const auto& c : batch.certificates) {
        auto it = std::lower_bound(by_key_.begin(), by_key_.end(), c.type.key,
                                   [](const auto& e, const std::string& k) { return e.first < k; });
        if (it != by_key_.end() && it->first == c.type.key) it->second = c;
        else by_key_.insert(it, {c.type.key, c});
    }
    for (const auto& c : batch.claims) {
        auto it = std::lower_bound(claims_.begin(), claims_.end(), c.n, [](const auto& e, int n) { return e.n < n; });
        if (it != claims_.end() && it->n == c.n) *it = c;
        else claims_.insert(it, c);
    }
}

const Certificate* CertificateSet::find(const std::string& key) const {
    auto it = std::lower_bound(by_key_.begin(), by_key_.end(), key, [](const auto& e, const std::string& k) { return e.first < k; });
    return it != by_key_.end() && it->first == key ? &it->second : nullptr;
}

std::vector<Certificate> CertificateSet::all() const {
    std::vector<Certificate> out;
    out.reserve(by_key_.size());
    for (const auto& e : by_key_) out.push_back(e.second);
    return out;
}

}  // namespace hexnode
