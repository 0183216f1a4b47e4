#include <algorithm>
#include <cmath>

#include "scene/scene.hpp"

namespace kpmp
{
    std::vector<Vec2> Shape::outline() const
    {
        switch (type)
        {
            case ShapeType::Box:
            {
                const double hx = 0.5 * width, hy = 0.5 * depth;
                return {{-hx, -hy}, {hx, -hy}, {hx, hy}, {-hx, hy}};
            }
            case ShapeType::Polygon:
                return vertices;
            case ShapeType::Circle:
                break;
        }
        return {};
    }

    double Shape::boundingRadius() const
    {
        if (type == ShapeType::Circle)
            return radius;
        double r = 0.0;
        for (const Vec2 &v : outline())
            r = std::max(r, length(v));
        return r;
    }

    double Shape::area() const
    {
        if (type == ShapeType::Circle)
            return M_PI * radius * radius;
        const std::vector<Vec2> o = outline();
        double a = 0.0;
        for (std::size_t i = 0; i < o.size(); ++i)
            a += cross(o[i], o[(i + 1) % o.size()]);
        return 0.5 * a;
    }
}  // namespace kpmp
