#pragma once
// The four panel kinds: each validates its data and draws itself into a box of the page.

#include "canvas.hpp"
#include "usvplot/chart.hpp"

#include <string>

namespace usv::plot::detail {

/// "line chart \"Mean return\"" or "line chart (untitled)", for error messages.
std::string describe(const char* kind, const std::string& title);

// Throw usv::InputError naming the chart, the item and the field when the data is inconsistent.
void validate(const LineChart& chart);
void validate(const BarChart& chart);
void validate(const HeatMap& chart);
void validate(const Scene& chart);

void draw(const Canvas& canvas, const Box& area, const LineChart& chart);
void draw(const Canvas& canvas, const Box& area, const BarChart& chart);
void draw(const Canvas& canvas, const Box& area, const HeatMap& chart);
void draw(const Canvas& canvas, const Box& area, const Scene& chart);

}  // namespace usv::plot::detail
