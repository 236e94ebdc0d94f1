#pragma once
// The binary importers (Capytaine NetCDF, BEMIO HDF5) run in a child process
// (core/isolated.h): libnetcdf and libhdf5 can abort, segfault or allocate gigabytes on a
// corrupted file, and that must end in one error line, not a dead `seaway`. The child reads,
// validates (hydro::validate) and sends the database back as the cache's exact JSON text
// (config/hydrodb/cache.h); the parent never touches the libraries' global state.
#include <filesystem>
#include <functional>
#include <string>

#include "core/isolated.h"
#include "hydro/database.h"

namespace seaway::config {

/// `read()` (one of read_capytaine, read_bemio) in a child under `limits`. Throws Error with
/// one line: the reader's own message, or "<file>: <library> crashed reading it (<signal>):
/// the file is corrupted or not a <format> file", "…: reading it needed more than N MiB …",
/// "…: reading it took more than N s of CPU …". `diagnostics`, when given, receives the
/// child's captured stderr (e.g. a sanitizer's report).
hydro::Database read_isolated(const std::filesystem::path& file, const std::string& library,
                              const std::string& format,
                              const std::function<hydro::Database()>& read,
                              const core::IsolationLimits& limits = {},
                              std::string* diagnostics = nullptr);

/// The limits the loader uses for `file`: 512 MiB plus 32 bytes per byte of the file (HDF5 data
/// can be compressed; a real database's arrays are a few MB), 120 s CPU. Measured: an 18 KB
/// corrupted BEMIO file makes libhdf5 take 1.17 GB and 4.4 s before its read fails; under this
/// limit its allocation fails at once and the read ends in the importer's error (0.13 s).
core::IsolationLimits reader_limits(const std::filesystem::path& file);

/// The loader's readers of the two binary formats: read_capytaine / read_bemio through
/// read_isolated under reader_limits(file).
hydro::Database read_capytaine_isolated(const std::filesystem::path& file,
                                        std::string* diagnostics = nullptr);
hydro::Database read_bemio_isolated(const std::filesystem::path& file, int body = 1,
                                    std::string* diagnostics = nullptr);

}  // namespace seaway::config
