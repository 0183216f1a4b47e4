#include "png_export.hpp"

#include <memory>

#include <cairo.h>
#include <librsvg/rsvg.h>

namespace cli
{
    bool writePng(const std::string &svg, const std::string &pngPath, std::string &error)
    {
        GError *gerror = nullptr;
        std::unique_ptr<RsvgHandle, decltype(&g_object_unref)> handle(
            rsvg_handle_new_from_data(reinterpret_cast<const guint8 *>(svg.data()), svg.size(), &gerror),
            g_object_unref);
        const auto failed = [&](const char *what) {
            error = std::string(what) + (gerror ? std::string(": ") + gerror->message : std::string());
            if (gerror)
                g_error_free(gerror);
            return false;
        };
        if (!handle)
            return failed("librsvg cannot read the SVG");
        gdouble width = 0.0, height = 0.0;
        if (!rsvg_handle_get_intrinsic_size_in_pixels(handle.get(), &width, &height) || width <= 0.0 || height <= 0.0)
            return failed("the SVG has no size in pixels");
        constexpr double kScale = 2.0;  // sharp enough for print at the SVG's size
        std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> surface(
            cairo_image_surface_create(CAIRO_FORMAT_ARGB32, static_cast<int>(width * kScale),
                                       static_cast<int>(height * kScale)),
            cairo_surface_destroy);
        std::unique_ptr<cairo_t, decltype(&cairo_destroy)> cr(cairo_create(surface.get()), cairo_destroy);
        const RsvgRectangle viewport{0.0, 0.0, width * kScale, height * kScale};
        if (!rsvg_handle_render_document(handle.get(), cr.get(), &viewport, &gerror))
            return failed("librsvg cannot render the SVG");
        if (cairo_surface_write_to_png(surface.get(), pngPath.c_str()) != CAIRO_STATUS_SUCCESS)
            return failed(("cannot write " + pngPath).c_str());
        return true;
    }
}  // namespace cli
