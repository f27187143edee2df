#include "unlit_shader.hpp"

#include "base_color.hpp"

namespace rasterpipe {

FragmentOutput UnlitShader::shade(const FragmentInput& input) const {
    Vec4f base = materialBaseColor(material_, input);
    if (alphaModeDiscards(material_, base.w)) return {{}, true};
    return {{base.x, base.y, base.z, alphaModeOutput(material_, base.w)}, false};
}

}  // namespace rasterpipe
