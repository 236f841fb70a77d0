#include "ship/sea_state.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace rotorsim::ship {

SeaStateCondition bales_north_atlantic_sea_state(int code) {
    switch (code) {
        case 0: return {0.0, 0.0};
        case 1: return {0.05, 5.0 * std::sqrt(0.05)};
        case 2: return {0.3, 7.5};
        case 3: return {0.88, 7.5};
        case 4: return {1.88, 8.8};
        case 5: return {3.25, 9.7};
        case 6: return {5.0, 12.4};
        case 7: return {7.5, 15.0};
        case 8: return {11.5, 16.4};
        case 9: return {14.0, 20.0};
        default:
            throw std::out_of_range("sea state code " + std::to_string(code) + " is outside 0..9");
    }
}

}  // namespace rotorsim::ship
