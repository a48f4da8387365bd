#include "core/robust/mu/block_structure.h"

#include <cmath>
#include <sstream>
#include <utility>

namespace aeromu::mu {

const char* BlockTypeName(BlockType type) {
  switch (type) {
    case BlockType::kRepeatedComplex: return "repeated complex scalar";
    case BlockType::kRepeatedReal: return "repeated real scalar";
    case BlockType::kFullComplex: return "full complex block";
  }
  return "unknown";
}

StatusOr<BlockStructure> BlockStructure::FromMussv(const std::vector<std::array<int, 2>>& rows) {
  std::vector<Block> blocks;
  blocks.reserve(rows.size());
  for (size_t i = 0; i < rows.size(); ++i) {
    const int a = rows[i][0];
    const int b = rows[i][1];
    std::ostringstream where;
    where << "blocks[" << i << "] = [" << a << "," << b << "]";
    if (a == 0) return InvalidArgument(where.str() + ": block size must be non-zero");
    if (b < 0) return InvalidArgument(where.str() + ": column count must be >= 0");
    if (a < 0 && b != 0) {
      return InvalidArgument(where.str() + ": real blocks must be repeated scalars [-r,0]");
    }
    Block blk;
    if (b == 0) {
      blk.type = a > 0 ? BlockType::kRepeatedComplex : BlockType::kRepeatedReal;
      blk.rows = blk.cols = std::abs(a);
    } else {
      blk.type = BlockType::kFullComplex;
      blk.rows = a;
      blk.cols = b;
    }
    blocks.push_back(blk);
  }
  return FromBlocks(std::move(blocks));
}

StatusOr<BlockStructure> BlockStructure::FromBlocks(std::vector<Block> blocks) {
  if (blocks.empty()) return InvalidArgument("blocks: the block structure is empty");
  BlockStructure s;
  for (size_t i = 0; i < blocks.size(); ++i) {
    const Block& b = blocks[i];
    std::ostringstream where;
    where << "blocks[" << i << "] (" << BlockTypeName(b.type) << " " << b.rows << "x" << b.cols << ")";
    if (b.rows <= 0 || b.cols <= 0) return InvalidArgument(where.str() + ": sizes must be positive");
    if (b.is_scalar_type() && b.rows != b.cols) {
      return InvalidArgument(where.str() + ": a repeated scalar block must be square");
    }
    s.row_offsets_.push_back(s.delta_cols_);
    s.col_offsets_.push_back(s.delta_rows_);
    s.delta_rows_ += b.rows;
    s.delta_cols_ += b.cols;
  }
  s.blocks_ = std::move(blocks);
  return s;
}

int BlockStructure::num_repeated_complex() const {
  int n = 0;
  for (const Block& b : blocks_) n += b.type == BlockType::kRepeatedComplex;
  return n;
}

int BlockStructure::num_full() const {
  int n = 0;
  for (const Block& b : blocks_) n += b.type == BlockType::kFullComplex;
  return n;
}

int BlockStructure::num_real() const {
  int n = 0;
  for (const Block& b : blocks_) n += b.type == BlockType::kRepeatedReal;
  return n;
}

bool BlockStructure::upper_bound_is_exact() const {
  if (has_real()) return false;
  int s = 0;
  int f = 0;
  for (const Block& b : blocks_) {
    // A 1x1 full block is a complex scalar: count it the cheaper way (F).
    if (b.type == BlockType::kFullComplex || (b.rows == 1 && b.cols == 1)) {
      ++f;
    } else {
      ++s;
    }
  }
  return 2 * s + f <= 3;
}

std::vector<std::array<int, 2>> BlockStructure::ToMussv() const {
  std::vector<std::array<int, 2>> out;
  for (const Block& b : blocks_) {
    switch (b.type) {
      case BlockType::kRepeatedComplex: out.push_back({b.rows, 0}); break;
      case BlockType::kRepeatedReal: out.push_back({-b.rows, 0}); break;
      case BlockType::kFullComplex: out.push_back({b.rows, b.cols}); break;
    }
  }
  return out;
}

std::string BlockStructure::ToString() const {
  std::ostringstream os;
  os << "[";
  const auto rows = ToMussv();
  for (size_t i = 0; i < rows.size(); ++i) {
    os << (i ? ";" : "") << rows[i][0] << "," << rows[i][1];
  }
  os << "]";
  return os.str();
}

Status BlockStructure::ValidateMatrix(const Eigen::MatrixXcd& m, const std::string& field) const {
  if (m.rows() != m_rows() || m.cols() != m_cols()) {
    std::ostringstream os;
    os << field << ": matrix is " << m.rows() << "x" << m.cols() << " but the block structure "
       << ToString() << " needs " << m_rows() << "x" << m_cols()
       << " (rows = sum of block columns, columns = sum of block rows)";
    return InvalidArgument(os.str());
  }
  for (Eigen::Index j = 0; j < m.cols(); ++j) {
    for (Eigen::Index i = 0; i < m.rows(); ++i) {
      if (!std::isfinite(m(i, j).real()) || !std::isfinite(m(i, j).imag())) {
        std::ostringstream os;
        os << field << "(" << i << "," << j << ") is not finite";
        return InvalidArgument(os.str());
      }
    }
  }
  return Status::Ok();
}

}  // namespace aeromu::mu
