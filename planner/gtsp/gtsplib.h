#pragma once
/// @file
/// GTSP-LIB files (Fischetti, Salazar & Toth 1997; Helsgaun 2015): a TSPLIB header plus `GTSP_SETS`
/// and a `GTSP_SET_SECTION` ("set_id v₁ v₂ … -1" per set, 1-based ids). Supported edge weights:
/// EUC_2D, CEIL_2D, ATT, GEO, GEOM (LKH's spherical metres) and EXPLICIT in FULL_MATRIX,
/// LOWER_DIAG_ROW, LOWER_ROW, UPPER_ROW, UPPER_DIAG_ROW (and the *_COL forms), with TSPLIB's
/// integer rounding, so that tour lengths match published optima.
#include <string>
#include <vector>

#include "planner/gtsp/instance.h"

namespace manitour::gtsp {

struct GtspLibOptions {
  /// Coordinate instances with at most this many vertices get a dense matrix; larger ones compute
  /// costs on the fly. Default 4000 (a 128 MB matrix).
  int max_dense_vertices = 4000;
};

/// Parses GTSP-LIB text. `file` names the source in error messages.
/// @throws InputError "FILE:LINE: expected …, found …" on malformed input.
Instance ParseGtspLib(const std::string& text, const std::string& file,
                      const GtspLibOptions& options = {});
/// Reads and parses a GTSP-LIB file. @throws InputError (missing file or malformed content).
Instance ReadGtspLib(const std::string& path, const GtspLibOptions& options = {});

/// GTSP-LIB text of `instance`: EXPLICIT FULL_MATRIX (TYPE GTSP or AGTSP), costs rounded to
/// integers.
/// @throws InputError if the instance has non-integral costs or more than 20000 vertices.
std::string FormatGtspLib(const Instance& instance, const std::string& name);
/// Writes FormatGtspLib() to `path` atomically.
void WriteGtspLib(const Instance& instance, const std::string& name, const std::string& path);

/// Reads a tour file: either TSPLIB TOUR_SECTION (1-based vertex ids, ended by -1 or EOF) or plain
/// whitespace-separated 1-based ids. Returns 0-based ids (not validated against an instance).
/// @throws InputError naming the line of a token that is not a positive integer.
Tour ReadTourFile(const std::string& path);

}  // namespace manitour::gtsp
