#pragma once
// render/settings.def as Python sees it: the stats' settings dict, the
// settings part of render()'s docstring and settings_schema(), which the
// Blender add-on builds its properties and panels from.
#include "python/arrays.h"
#include "render/settings.h"

#include <string>

namespace assm::python {

py::dict settings_dict(const render::RenderSettings& s);  // keyword -> value (enums by name)
const std::string& settings_doc();                       // "name (default; range): tip.", one per line

}  // namespace assm::python
