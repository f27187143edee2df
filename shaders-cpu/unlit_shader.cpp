#include "unlit_shader.hpp"

#include "base_color.hpp"

namespace rasterpipe {

VaryingMask UnlitShader::varyingsRead() const { return materialVaryingsRead(material_); }

void UnlitShader::shade(const FragmentBatch& batch, FragmentBatchOutput& out) const {
    materialBaseColors(material_, batch, out);
    if (material_.alphaMode == AlphaMode::Opaque) {
        for (int lane = 0; lane < batch.laneCount(); ++lane) out.color[3][lane] = 1.0f;
        return;
    }
    for (int lane = 0; lane < batch.laneCount(); ++lane) {
        float alpha = out.color[3][lane];
        if (alphaModeDiscards(material_, alpha)) out.discardMask |= 1u << lane;
        out.color[3][lane] = alphaModeOutput(material_, alpha);
    }
}

}  // namespace rasterpipe
