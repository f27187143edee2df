#include <rasterpipe/debug/line_chart.hpp>

#include <algorithm>
#include <cmath>
#include <memory>

#include <rasterpipe/debug/bitmap_font.hpp>
#include <rasterpipe/image/color.hpp>
#include <rasterpipe/math/transforms.hpp>
#include <rasterpipe/pipeline/render.hpp>
#include <rasterpipe/scene/scene.hpp>

namespace rasterpipe::debug {

namespace {

// Margins in pixels: room for tick labels on the left and below, the title above, the
// legend on the right.
constexpr int kLeft = 56, kBottom = 34, kTop = 40, kRight = 260;
constexpr int kChartSamples = 4;
// Below this a log-scale value is drawn at the floor.
constexpr double kLogFloor = 1e-300;

Vec4f linearColour(std::array<std::uint8_t, 3> rgb) {
    return srgbToLinear(Vec4f{rgb[0] / 255.0f, rgb[1] / 255.0f, rgb[2] / 255.0f, 1.0f});
}

MeshInstance lineInstance(std::string name, std::vector<Vec3d> points, bool strip, std::array<std::uint8_t, 3> rgb) {
    auto mesh = std::make_shared<ObjectSpaceMesh>();
    mesh->name = name;
    mesh->topology = Topology::Lines;
    for (const Vec3d& p : points) {
        ObjectSpaceVertex v;
        v.position = p;
        mesh->vertices.push_back(v);
    }
    const std::uint32_t n = static_cast<std::uint32_t>(points.size());
    if (strip) {
        for (std::uint32_t i = 0; i + 1 < n; ++i) mesh->indices.insert(mesh->indices.end(), {i, i + 1});
    } else {
        for (std::uint32_t i = 0; i + 1 < n; i += 2) mesh->indices.insert(mesh->indices.end(), {i, i + 1});
    }
    MeshInstance instance;
    instance.name = std::move(name);
    instance.mesh = std::move(mesh);
    instance.material.shading = ShadingModel::Unlit;
    instance.material.baseColorFactor = linearColour(rgb);
    return instance;
}

std::string powerLabel(int exponent) { return exponent == 0 ? "1" : "1e" + std::to_string(exponent); }

}  // namespace

Srgb8Image drawLineChart(const LineChart& chart, int width, int height) {
    // Data range in decades.
    double xLo = 1e300, xHi = -1e300, yLo = 1e300, yHi = -1e300;
    for (const ChartSeries& s : chart.series) {
        for (std::size_t i = 0; i < s.x.size(); ++i) {
            xLo = std::min(xLo, std::log10(s.x[i]));
            xHi = std::max(xHi, std::log10(s.x[i]));
            if (s.y[i] > kLogFloor) {
                yLo = std::min(yLo, std::log10(s.y[i]));
                yHi = std::max(yHi, std::log10(s.y[i]));
            }
        }
    }
    if (!(xHi >= xLo)) xLo = 0, xHi = 1;
    if (!(yHi >= yLo)) yLo = -1, yHi = 0;
    const int x0 = static_cast<int>(std::floor(xLo)), x1 = std::max(x0 + 1, static_cast<int>(std::ceil(xHi)));
    const int y0 = static_cast<int>(std::floor(yLo)), y1 = std::max(y0 + 1, static_cast<int>(std::ceil(yHi)));
    const double plotW = width - kLeft - kRight, plotH = height - kTop - kBottom;
    // Plot coordinates: pixels from the bottom-left corner of the image, y up.
    auto px = [&](double logX) { return kLeft + (logX - x0) / (x1 - x0) * plotW; };
    auto py = [&](double logY) { return kBottom + (logY - y0) / (y1 - y0) * plotH; };

    Scene scene;
    scene.width = width;
    scene.height = height;
    scene.samples = kChartSamples;
    scene.background = linearColour({30, 34, 40});
    scene.camera.kind = ProjectionKind::Orthographic;
    scene.camera.xmag = width / 2.0;
    scene.camera.ymag = height / 2.0;
    scene.camera.znear = 0.5;
    scene.camera.zfar = 10;
    scene.camera.cameraToWorld = translate(Vec3d{width / 2.0, height / 2.0, 5});
    std::vector<Vec3d> grid, frame;
    for (int e = x0; e <= x1; ++e) grid.insert(grid.end(), {Vec3d{px(e), py(y0), -1}, Vec3d{px(e), py(y1), -1}});
    for (int e = y0; e <= y1; ++e) grid.insert(grid.end(), {Vec3d{px(x0), py(e), -1}, Vec3d{px(x1), py(e), -1}});
    scene.instances.push_back(lineInstance("grid", grid, false, {62, 68, 78}));
    frame = {Vec3d{px(x0), py(y0), 0}, Vec3d{px(x1), py(y0), 0}, Vec3d{px(x1), py(y1), 0}, Vec3d{px(x0), py(y1), 0}, Vec3d{px(x0), py(y0), 0}};
    scene.instances.push_back(lineInstance("frame", frame, true, {160, 160, 160}));
    for (const ChartSeries& s : chart.series) {
        std::vector<Vec3d> points;
        for (std::size_t i = 0; i < s.x.size(); ++i) {
            double ly = s.y[i] > kLogFloor ? std::log10(s.y[i]) : y0;
            points.push_back({px(std::log10(s.x[i])), py(std::max<double>(ly, y0)), 1});
        }
        scene.instances.push_back(lineInstance(s.name, points, true, s.rgb));
    }
    Srgb8Image image = encodeToSrgb8(renderScene(scene).framebuffer.resolve(), false);

    // Labels, in image rows (0 at the top).
    const std::array<std::uint8_t, 3> ink{225, 225, 225};
    auto row = [&](double plotY) { return static_cast<int>(std::lround(height - plotY)); };
    for (int e = x0; e <= x1; ++e) {
        std::string label = powerLabel(e);
        drawText(image, static_cast<int>(px(e)) - textWidth(label) / 2, row(py(y0)) + 5, label, ink);
    }
    for (int e = y0; e <= y1; ++e) {
        std::string label = powerLabel(e);
        drawText(image, kLeft - 6 - textWidth(label), row(py(e)) - kGlyphHeight / 2, label, ink);
    }
    drawText(image, kLeft, 6, chart.title, ink);
    drawText(image, kLeft + static_cast<int>(plotW) / 2 - textWidth(chart.xLabel) / 2, height - kGlyphHeight - 4, chart.xLabel, ink);
    drawText(image, 4, 6 + kLineAdvance, chart.yLabel, ink);
    int legendY = kTop + 4;
    for (const ChartSeries& s : chart.series) {
        int lx = width - kRight + 12;
        for (int y = legendY + 2; y < legendY + 5; ++y)
            for (int x = lx; x < lx + 14; ++x)
                for (int c = 0; c < 3; ++c) image.bytes[(static_cast<std::size_t>(y) * image.width + x) * image.channels + c] = s.rgb[c];
        drawText(image, lx + 20, legendY, s.name, ink);
        legendY += kLineAdvance + 2;
    }
    return image;
}

}  // namespace rasterpipe::debug
