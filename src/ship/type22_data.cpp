#include "ship/type22_data.hpp"

#include <cmath>

namespace rotorsim::ship {

double imo_roll_period(double beam, double draught, double waterline_length, double metacentric_height) {
    const double c = 0.373 + 0.023 * beam / draught - 0.043 * waterline_length / 100.0;
    return 2.0 * c * beam / std::sqrt(metacentric_height);
}

}  // namespace rotorsim::ship
