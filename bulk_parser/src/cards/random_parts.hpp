#pragma once
// Internal pieces of the random-response card family (random.cpp, random_xref.cpp): the TABRND1
// field reader shared with TABLED1 (dynamics_tables.cpp) and the cross-reference passes that
// cross_reference.cpp calls.
#include "cvm/bulk_parser/card_reader.hpp"
#include "cvm/bulk_parser/cards/random.hpp"
#include "cvm/bulk_parser/cross_reference.hpp"

namespace cvm::bulk {

void tabrnd1_fields(const CardReader& r, Tabrnd1& c);
void index_random_cards(const BulkData& b, IdIndex& index, XrefContext& ctx);
void check_random_cards(const BulkData& b, XrefContext& ctx);

}  // namespace cvm::bulk
