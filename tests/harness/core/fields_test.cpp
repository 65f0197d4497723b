// feed_fields (harness/core/fields.h): a struct is fed as its visit() list,
// names and values, so a key made from it changes with any field it names.
#include "harness/core/fields.h"

#include <gtest/gtest.h>

#include <cstring>
#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "tests/support/field_perturbation.h"

namespace gooch {
namespace {

// Records what is fed, byte for byte.
struct Recorder {
  std::string bytes_fed;
  void bytes(const void* data, std::size_t size) { bytes_fed.append(static_cast<const char*>(data), size); }
};

template <typename T>
std::string fed(const T& value) {
  Recorder r;
  feed_fields(r, value);
  return r.bytes_fed;
}

struct Inner {
  int a = 1;
  std::optional<double> b;
  template <typename F>
  void visit(F&& f) const {
    f("a", a);
    f("b", b);
  }
};

struct Outer {
  std::string text = "t";
  Inner inner;
  std::vector<float> values{1.0f, 2.0f};
  std::map<std::string, double> options{{"k", 1.0}};
  std::variant<int, Inner> choice = 3;
  bool flag = false;
  template <typename F>
  void visit(F&& f) const {
    f("text", text);
    f("inner", inner);
    f("values", values);
    f("options", options);
    f("choice", choice);
    f("flag", flag);
  }
};

TEST(FeedFields, StringsAreLengthPrefixedSoNeighboursCannotTradeCharacters) {
  const std::pair<std::string, std::string> ab_c{"ab", "c"}, a_bc{"a", "bc"};
  EXPECT_NE(fed(ab_c), fed(a_bc));
}

// Inner with its second field under another name.
struct Renamed {
  int a = 1;
  std::optional<double> c;
  template <typename F>
  void visit(F&& f) const {
    f("a", a);
    f("c", c);
  }
};

TEST(FeedFields, NamesAreFedWithValues) {
  // The same values under other names are other inputs.
  EXPECT_NE(fed(Inner{}), fed(Renamed{}));
  EXPECT_EQ(fed(Inner{}), fed(Inner{}));
}

TEST(FeedFields, EveryFieldReachedThroughVisitChangesWhatIsFed) {
  const Outer base;
  const std::string before = fed(base);
  int changes = 0;
  testing::for_each_field_change<Outer>(base, [&](const Outer& changed, const std::string& path) {
    EXPECT_NE(fed(changed), before) << path;
    ++changes;
  });
  // text, inner.a, inner.b, values, options, choice (the int), flag
  EXPECT_EQ(changes, 7);
  EXPECT_EQ(visited_field_count(base), 6);
}

TEST(FeedFields, APointerFeedsWhatItPointsAt) {
  const Inner one, other{2, {}};
  const Inner* p = &one;
  const Inner* q = &other;
  const Inner* none = nullptr;
  EXPECT_NE(fed(p), fed(q));
  EXPECT_NE(fed(p), fed(none));
  const Inner copy = one;
  const Inner* r = &copy;
  EXPECT_EQ(fed(p), fed(r));  // the value, not the address
}

}  // namespace
}  // namespace gooch
