#include "render/settings.h"

#include "core/light_split.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace assm::render {
namespace {

static_assert(std::size(kLightSplitItems) == kMaxLightSplit + 1 &&
              kLightSplitItems[kMaxLightSplit].value == kMaxLightSplit);

std::string item_list(std::span<const EnumItem> items) {
  std::string out;
  for (size_t k = 0; k < items.size(); ++k)
    out += (k == 0 ? "" : k + 1 == items.size() ? " or " : ", ") + std::string(items[k].name);
  return out;
}

template <class T>
void check(const T& v, const SettingInfo& info) {
  const std::string name =
      std::string(info.name) + (info.section.empty() ? "" : " (section " + std::string(info.section) + ")");
  if constexpr (std::is_enum_v<T>) {
    if (item_name(info.items, int(v)) == "?") throw std::invalid_argument(name + " has no value " + format_number(int(v)));
  } else if constexpr (!std::is_same_v<T, bool>) {
    if (!info.items.empty()) {
      if (item_name(info.items, int(v)) == "?")
        throw std::invalid_argument(name + " must be " + item_list(info.items) + ", got " + format_number(double(v)));
    } else if (!(double(v) >= info.min && double(v) <= info.max)) {  // NaN fails too
      throw std::invalid_argument(name + " must be in [" + format_number(info.min) + ", " + format_number(info.max) + "]" +
                                  (info.unit.empty() ? "" : " " + std::string(info.unit)) + ", got " +
                                  format_number(double(v)));
    }
  }
}

}  // namespace

std::string format_number(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", v);
  return b;
}

void validate(const RenderSettings& s) {
  for_each_setting(s, [](const auto& v, const SettingInfo& info) { check(v, info); });
}

std::string_view item_name(std::span<const EnumItem> items, int value) {
  for (const EnumItem& it : items)
    if (it.value == value) return it.name;
  return "?";
}

int item_value(const SettingInfo& info, std::string_view name) {
  for (const EnumItem& it : info.items)
    if (it.name == name) return it.value;
  throw std::invalid_argument("unknown " + std::string(info.name) + " '" + std::string(name) + "' (" +
                              item_list(info.items) + ")");
}

namespace {
template <class T>
T from_name(std::string_view setting, const std::string& s) {
  RenderSettings d;
  int value = 0;
  for_each_setting(d, [&](const auto& field, const SettingInfo& info) {
    if constexpr (std::is_same_v<std::remove_cvref_t<decltype(field)>, T>)
      if (info.name == setting) value = item_value(info, s);
  });
  return T(value);
}
}  // namespace

Method method_from_string(const std::string& s) { return from_name<Method>("method", s); }
Integral integral_from_string(const std::string& s) { return from_name<Integral>("integral", s); }
Backend backend_from_string(const std::string& s) { return from_name<Backend>("device", s); }
std::string to_string(Method m) { return std::string(item_name(kMethodItems, int(m))); }
std::string to_string(Backend b) { return std::string(item_name(kBackendItems, int(b))); }

}  // namespace assm::render
