#pragma once
/// Internal to apps/: drawing pieces the commands' pictures share (styles, pushers, objects, the
/// band that keeps the legend off the drawing).

#include <functional>
#include <string>

#include "geometry/planar.hpp"
#include "geometry/svg.hpp"
#include "regions/mechanics/hand_profile.hpp"
#include "regions/mechanics/object_shape.hpp"

namespace pushgrasp::apps {

geometry::SvgStyle Style(const std::string& fill, double fill_opacity, const std::string& stroke, double width,
                         const std::string& dash = "");

/// The outline of the points within r > 0 of the segment [a, b], a != b, counter-clockwise.
geometry::Ring2d CapsuleRing(const geometry::Vec2& a, const geometry::Vec2& b, double r);

/// The parts of a pusher, each point mapped by `to_world`; zero-radius parts (the palm) are
/// thick lines, disks circles, capsules outlines.
void DrawProfile(const mechanics::PusherProfile& profile,
                 const std::function<geometry::Vec2(const geometry::Vec2&)>& to_world,
                 const geometry::SvgStyle& style, geometry::SvgDocument& svg);

/// The object's footprint at (x, y, theta); a cylinder gets a radius line along its x axis so
/// that its rotation shows.
void DrawObject(const mechanics::ObjectShape& shape, double x, double y, double theta,
                const geometry::SvgStyle& style, geometry::SvgDocument& svg);

/// Extends the drawing upwards so that `legend_rows` legend rows (top-left corner) do not
/// cover it. Call after everything else is drawn.
void ReserveLegendBand(int legend_rows, double width_px, double margin_fraction, geometry::SvgDocument& svg);

}  // namespace pushgrasp::apps
