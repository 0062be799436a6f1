#include "python/settings.h"


namespace assm::python {
namespace {

template <class T>
py::object value(const T& v, const render::SettingInfo& info) {
  if constexpr (std::is_enum_v<T>) return py::str(std::string(render::item_name(info.items, int(v))));
  else return py::cast(v);
}

template <class T>
const char* kind() {
  if constexpr (std::is_enum_v<T>) return "enum";
  else if constexpr (std::is_same_v<T, bool>) return "bool";
  else if constexpr (std::is_same_v<T, int>) return "int";
  else return "float";
}

std::string text(const py::handle& v) { return py::str(v); }

}  // namespace

py::dict settings_dict(const render::RenderSettings& s) {
  py::dict d;
  render::for_each_setting(s, [&](const auto& v, const render::SettingInfo& info) {
    d[py::str(std::string(info.name))] = value(v, info);
  });
  return d;
}

const std::string& settings_doc() {
  static const std::string doc = [] {
    std::string out;
    const render::RenderSettings d;
    render::for_each_setting(d, [&](const auto& v, const render::SettingInfo& info) {
      using T = std::remove_cvref_t<decltype(v)>;
      out += "  " + std::string(info.name) + " (" + text(value(v, info));
      if (!info.items.empty()) {
        out += "; ";
        for (size_t k = 0; k < info.items.size(); ++k) {
          if (k) out += ", ";
          out += std::string(info.items[k].name);
        }
      } else if constexpr (!std::is_same_v<T, bool>) {
        out += "; " + render::format_number(info.min) + " to " + render::format_number(info.max);
      }
      if (!info.unit.empty()) out += " " + std::string(info.unit);
      out += "): " + std::string(info.tip);
      if (!info.section.empty()) out += " (section " + std::string(info.section) + ")";
      out += ".\n";
    });
    return out;
  }();
  return doc;
}

void bind_settings(py::module_& m) {
  m.def(
      "settings_schema",
      [] {
        py::list out;
        const render::RenderSettings d;
        render::for_each_setting(d, [&](const auto& v, const render::SettingInfo& info) {
          using T = std::remove_cvref_t<decltype(v)>;
          py::dict e;
          e["name"] = std::string(info.name);
          e["kind"] = kind<T>();
          e["default"] = value(v, info);
          e["label"] = std::string(info.label);
          e["description"] = std::string(info.tip);
          e["min"] = info.min;
          e["max"] = info.max;
          e["soft_min"] = info.soft_min != 0.0 ? info.soft_min : info.min;
          e["soft_max"] = info.soft_max != 0.0 ? info.soft_max : info.max;
          py::list items;
          for (const render::EnumItem& it : info.items)
            items.append(py::make_tuple(std::string(it.name), std::string(it.label), std::string(it.tip), it.value));
          e["items"] = items;
          e["unit"] = std::string(info.unit);
          e["section"] = std::string(info.section);
          e["panel"] = info.panel == "-" ? py::object(py::none()) : py::object(py::str(std::string(info.panel)));
          py::list methods;
          for (size_t a = 0; a < info.methods.size();) {
            const size_t b = std::min(info.methods.find(' ', a), info.methods.size());
            if (b > a) methods.append(std::string(info.methods.substr(a, b - a)));
            a = b + 1;
          }
          e["methods"] = methods;
          e["blender"] = info.panel == "-" ? py::object(py::none())
                                           : py::object(py::str(std::string(info.blender.empty() ? info.name
                                                                                                 : info.blender)));
          e["header"] = info.header;
          out.append(e);
        });
        return out;
      },
      "Every render() setting, in the order of render/settings.def: a list of dicts with 'name' (the "
      "keyword), 'kind' (bool, int, float or enum), 'default', 'label', 'description', 'min', 'max', "
      "'soft_min', 'soft_max', 'items' ((name, label, description, value) tuples: an enum's values or an "
      "int's allowed ones), 'unit', 'section' (the paper's), 'panel' (the Blender panel, '' the main one, "
      "None when not a Blender property), 'methods' (those it applies to; empty: every one), 'blender' "
      "(the Blender property's name, None when there is none) and 'header' (a switch drawn in its "
      "panel's header).");
}

}  // namespace assm::python
