#include "certification.h"

#include <ctime>
#include <sstream>

namespace hexnode {

namespace {

std::string now_utc() {
    std::time_t t = std::time(nullptr);
    char buf[32];
    std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
    return buf;
}

}  // namespace

std::string resolution_name(const CertifyReport::Exception& e) { return e.rule == Rule::none ? name(TypeStatus::open) : name(e.rule); }

nlohmann::json certify_report_json(const CertifyReport& rep, const CertifyOptions& o, const std::string& db_path) {
    nlohmann::json j;
    j["db"] = db_path;
    j["max_vertices"] = o.max_n;
    j["max_valence"] = o.max_valence;
    j["slack"] = o.slack;
    j["order"] = name(o.order);
    j["explore_slack"] = o.explore_slack;
    j["order_description"] = describe(o.order);
    if (o.order != TreeOrder::first) {
        auto& st = rep.order_stats;
        auto hist = [](const auto& m) {
            nlohmann::json h = nlohmann::json::object();
            for (auto& [k, v] : m) {
                std::ostringstream s;
                s << k;
                h[s.str()] = v;
            }
            return h;
        };
        j["order_stats"] = {{"exact", st.exact}, {"not_exact", st.not_exact}, {"splits", hist(st.splits)},
                            {"gap", hist(st.gap)}, {"quality", hist(st.quality)}};
    }
    j["rows"] = nlohmann::json::array();
    for (auto& r : rep.rows)
        j["rows"].push_back({{"n", r.n}, {"total", r.total}, {"leaf", r.leaf}, {"prop1", r.prop1},
                             {"shrinking", r.shrinking}, {"fixpoint", r.fixpoint}, {"open", r.open},
                             {"prop1_no_path", r.prop1_no_path}, {"prop1_not_shrinking", r.prop1_not_shrinking},
                             {"seconds", r.seconds}});
    j["exceptions"] = nlohmann::json::array();
    for (auto& e : rep.exceptions)
        j["exceptions"].push_back({{"key", e.key}, {"signature", e.signature}, {"resolved_by", resolution_name(e)}, {"tree_size", e.tree_size}});
    j["extra_types"] = rep.extra_types;
    j["splits"] = rep.splits_stored;
    j["open"] = rep.open;
    j["seconds"] = rep.seconds;
    return j;
}

CertifyReport certify_database(CertificateDb& db, const CertifyOptions& o, bool resume, const std::string& command) {
    const std::string started = now_utc();
    const std::vector<SettledType> settled = resume ? db.settled_types() : std::vector<SettledType>{};
    auto rep = certify(o, settled, [&](const CertificateBatch& b) { db.store(b); });
    const std::string bounds = class_bounds(o);
    db.begin();
    db.add_run(command, bounds, started, rep.seconds, certify_report_json(rep, o, db.path()).dump());
    db.set_meta("class", bounds);
    db.commit();
    return rep;
}

}  // namespace hexnode
