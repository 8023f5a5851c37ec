#include "aerobat/simulation/campaign_shards.h"

#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>

#include "aerobat/error.h"
#include "aerobat/io/files.h"
#include "aerobat/io/hex.h"
#include "aerobat/io/yaml_reader.h"

namespace aerobat::simulation {

namespace {

namespace fs = std::filesystem;

struct ShardTable {
  std::string shard_line, header;
  std::vector<std::string> rows;
};

ShardTable read_shard_table(const std::string& path) {
  std::istringstream in(io::yaml::read_text_file(path));
  ShardTable t;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (number == 1) {
      if (line.rfind("# aerobat ", 0) != 0 || line.find(" shard=") == std::string::npos) {
        throw InputError(path, 1, "shard", "is not a shard's table: its first line must be the shard line", line.substr(0, 80));
      }
      t.shard_line = line;
    } else if (number == 2) {
      t.header = line;
    } else if (!line.empty()) {
      t.rows.push_back(line);
    }
  }
  if (t.header.empty()) throw InputError(path, 0, "", "no header after the shard line");
  return t;
}

/// The shard line's fields: command, i, n, items, campaign.
struct ShardId {
  std::string command, campaign;
  std::size_t index = 0, count = 0, items = 0;
};

ShardId parse_shard_line(const std::string& line, const std::string& path) {
  ShardId id;
  char command[64] = {0}, campaign[32] = {0};
  unsigned long i = 0, n = 0, items = 0;
  if (std::sscanf(line.c_str(), "# aerobat %63s shard=%lu/%lu items=%lu campaign=%31s", command, &i, &n, &items,
                  campaign) != 5 ||
      i < 1 || i > n) {
    throw InputError(path, 1, "shard", "malformed shard line", line.substr(0, 120));
  }
  id.command = command;
  id.campaign = campaign;
  id.index = i;
  id.count = n;
  id.items = items;
  return id;
}

}  // namespace

std::uint64_t campaign_fingerprint(const std::vector<std::string>& labels) {
  std::string text;
  for (const std::string& label : labels) text += label + "\n";
  return io::fnv1a_64(text);
}

std::string shard_line(const std::string& command, Shard shard, std::size_t items, std::uint64_t campaign) {
  char buffer[160];
  std::snprintf(buffer, sizeof buffer, "# aerobat %s shard=%zu/%zu items=%zu campaign=%016llx", command.c_str(),
                shard.index, shard.count, items, static_cast<unsigned long long>(campaign));
  return buffer;
}

const std::vector<std::string>& campaign_tables() {
  static const std::vector<std::string> tables = {"metrics.csv", "critical.csv", "points.csv"};
  return tables;
}

void merge_campaign_shards(const std::vector<std::string>& dirs, const std::string& out_dir) {
  if (dirs.empty()) throw InputError("", 0, "shards", "no shard directories given");
  // The first table each shard holds identifies it.
  std::vector<std::string> present;
  for (const std::string& table : campaign_tables()) {
    if (fs::exists(dirs.front() + "/" + table)) present.push_back(table);
  }
  if (present.empty()) throw InputError(dirs.front(), 0, "shards", "holds none of metrics.csv, critical.csv, points.csv");
  std::vector<ShardId> ids;
  for (const std::string& dir : dirs) {
    const std::string path = dir + "/" + present.front();
    ids.push_back(parse_shard_line(read_shard_table(path).shard_line, path));
  }
  const ShardId& first = ids.front();
  std::map<std::size_t, std::size_t> by_index;  // shard index -> position in dirs
  for (std::size_t k = 0; k < ids.size(); ++k) {
    const ShardId& id = ids[k];
    if (id.command != first.command || id.campaign != first.campaign || id.count != first.count ||
        id.items != first.items) {
      throw InputError(dirs[k], 1, "shard",
                       "belongs to another campaign: " + id.command + " " + id.campaign + " (" + std::to_string(id.count) +
                           " shards) against " + first.command + " " + first.campaign + " (" +
                           std::to_string(first.count) + " shards)");
    }
    if (!by_index.emplace(id.index, k).second) {
      throw InputError(dirs[k], 1, "shard", "shard given twice", std::to_string(id.index) + "/" + std::to_string(id.count));
    }
  }
  for (std::size_t i = 1; i <= first.count; ++i) {
    if (!by_index.count(i)) throw InputError("", 0, "shards", "shard missing", std::to_string(i) + "/" + std::to_string(first.count));
  }
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (!fs::is_directory(out_dir)) throw InputError(out_dir, 0, "--output", "cannot create the directory");
  for (const std::string& table : present) {
    std::string merged;
    for (const auto& [index, k] : by_index) {
      const std::string path = dirs[k] + "/" + table;
      const ShardTable t = read_shard_table(path);
      if (merged.empty()) merged = t.header + "\n";
      else if (t.header + "\n" != merged.substr(0, t.header.size() + 1)) {
        throw InputError(path, 2, "header", "differs from the first shard's");
      }
      for (const std::string& row : t.rows) merged += row + "\n";
    }
    io::write_file_atomically(out_dir + "/" + table, merged);
  }
  for (const auto& [index, k] : by_index) {
    const fs::path logs = fs::path(dirs[k]) / "logs";
    if (!fs::is_directory(logs)) continue;
    fs::create_directories(fs::path(out_dir) / "logs");
    for (const auto& entry : fs::directory_iterator(logs)) {
      fs::copy_file(entry.path(), fs::path(out_dir) / "logs" / entry.path().filename(), fs::copy_options::overwrite_existing);
    }
  }
}

}  // namespace aerobat::simulation
