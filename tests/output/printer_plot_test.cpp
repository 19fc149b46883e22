// Golden-file and behaviour tests of the line-printer plot layout.

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "output/printer_plot.hpp"

namespace {

frate::PrinterPlot small_plot() {
  frate::PrinterPlot p;
  p.run_line = "FRATX1 RUN .11 SWEEP RATE = 0. INPUT MOTION: DIN = .500";
  p.group = 1;
  p.group_title = "VERTICAL (Z) INPUT MOTION";
  p.legends = {"VERTICAL INPUT, B TRUCK, LEFT SIDE, INCHES", "CROSS LEVEL INPUT, B TRUCK, INCHES",
               "VERTICAL INPUT, A TRUCK, LEFT SIDE, INCHES", "CROSS LEVEL INPUT, A TRUCK, INCHES"};
  p.t = {9.5, 9.51, 9.52, 9.53, 9.54};
  p.curves = {{-0.5, -0.25, 0.0, 0.25, 0.5},
              {0.5, 0.25, 0.0, -0.25, -0.5},
              {0.0, 0.0, 0.0, 0.0, 0.0},
              {0.1, 0.2, 0.3, 0.4, 0.5}};
  p.width = 60;
  return p;
}

std::string read_file(const std::string& path) {
  std::ifstream f(path);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

TEST(OutputPrinterPlot, MatchesGoldenLayout) {
  const std::string got = frate::render_printer_plot(small_plot());
  const std::string golden_path = FRATE_SOURCE_DIR "/tests/output/golden/printer_plot_small.txt";
  const std::string want = read_file(golden_path);
  if (want != got) {
    std::ofstream(golden_path + ".new") << got;
  }
  EXPECT_EQ(want, got) << "layout changed; the new output is in " << golden_path << ".new";
}

TEST(OutputPrinterPlot, SymbolsAndCoincidence) {
  const std::string got = frate::render_printer_plot(small_plot());
  std::istringstream in(got);
  std::string line;
  std::vector<std::string> rows;
  while (std::getline(in, line))
    if (line.rfind("   9.5", 0) == 0) rows.push_back(line);
  ASSERT_EQ(rows.size(), 5u);
  // at t = 9.52 curves 1, 2 and 3 are all zero: one cell, drawn as '*'
  EXPECT_NE(rows[2].find('*'), std::string::npos);
  EXPECT_EQ(rows[2].find('1'), std::string::npos);
  // at t = 9.50 curve 1 is the minimum: the first cell of the scale
  EXPECT_EQ(rows[0][10], '1');
  // and curve 2 the maximum: the last cell
  EXPECT_EQ(rows[0][70], '2');
}

TEST(OutputPrinterPlot, HeadingsAsTheManualPrintsThem) {
  const std::string got = frate::render_printer_plot(small_plot());
  EXPECT_EQ(got.rfind("MULTIPLE PLOT TIME HISTORY\n", 0), 0u);
  EXPECT_NE(got.find("FRATX1 RUN .11 SWEEP RATE = 0. INPUT MOTION: DIN = .500\n"), std::string::npos);
  EXPECT_NE(got.find("PLOT 1  VERTICAL (Z) INPUT MOTION\n"), std::string::npos);
  EXPECT_NE(got.find("1=VERTICAL INPUT, B TRUCK, LEFT SIDE, INCHES\n"), std::string::npos);
}

TEST(OutputFortranF, CdcStyle) {
  EXPECT_EQ(frate::fortran_f(0.5, 3), ".500");
  EXPECT_EQ(frate::fortran_f(9.5, 3), "9.500");
  EXPECT_EQ(frate::fortran_f(-0.25, 3), "-.250");
  EXPECT_EQ(frate::fortran_f(0.0, 3), "0.");
  EXPECT_EQ(frate::fortran_f(0.11, 2), ".11");
}

}  // namespace
