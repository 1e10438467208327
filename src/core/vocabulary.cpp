#include "vocabulary.h"

#include <array>
#include <iterator>

namespace hexnode {

namespace {

// The tables: entry i is the text of the enum value i.
constexpr std::array<const char*, 4> kClass{"regular", "curve", "node", "anomaly"};
constexpr std::array<const char*, 3> kStatus{"leaf", "certified", "open"};
constexpr std::array<const char*, 7> kRule{"", "leaf", "base", "prop1", "shrinking", "fixpoint", "exception"};
constexpr std::array<const char*, 4> kProp1{"not_applicable", "no_path", "found", "found_not_shrinking"};

template <class E> constexpr const auto& table();
template <> constexpr const auto& table<TypeClass>() { return kClass; }
template <> constexpr const auto& table<TypeStatus>() { return kStatus; }
template <> constexpr const auto& table<Rule>() { return kRule; }
template <> constexpr const auto& table<Prop1Status>() { return kProp1; }

template <class E>
const char* lookup(E v) {
    return table<E>()[static_cast<size_t>(v)];
}

}  // namespace

const char* name(TypeClass v) { return lookup(v); }
const char* name(TypeStatus v) { return lookup(v); }
const char* name(Rule v) { return lookup(v); }
const char* name(Prop1Status v) { return lookup(v); }

template <class E>
std::optional<E> parse(std::string_view text) {
    const auto& t = table<E>();
    for (size_t i = 0; i < t.size(); ++i)
        if (text == t[i]) return static_cast<E>(i);
    return std::nullopt;
}

template std::optional<TypeClass> parse<TypeClass>(std::string_view);
template std::optional<TypeStatus> parse<TypeStatus>(std::string_view);
template std::optional<Rule> parse<Rule>(std::string_view);
template std::optional<Prop1Status> parse<Prop1Status>(std::string_view);

}  // namespace hexnode
