#pragma once
// Hull and deck data of the default ship: a Type 22 Batch 2 frigate (ex-HMS London, now Romanian
// "Regina Maria", the ship of Van Hoydonck 2006). All numbers in one place, each with its source.
// Provenance labels (from /work/shared/notes/ship-motion.md, "the note"):
//   P primary source, T third-party copy, D derived in the note, E engineering estimate (reason given).
// No published Type 22 RAO, trial record, GM or KG was found (note section 8): the response built
// on these numbers is model output (D) on estimated hull data (E).
namespace rotorsim::ship {

struct ShipHullData {
    double length;                      // m, length of the box hull used by the RAOs
    double beam;                        // m, maximum beam B0 (the RAOs use Cb * B0)
    double draught;                     // m, hull draught T (without sonar dome)
    double block_coefficient;           // -, Cb
    double roll_period;                 // s, natural roll period T_phi
    double roll_damping_ratio;          // -, zeta_phi (viscous + fins, equivalent linear)
    double roll_effective_slope;        // -, r in H4 = i r k sin(beta) / (...)
    double yaw_factor;                  // -, c_psi of the yaw estimate
    double cg_height_above_waterline;   // m, h_CG (CG above the calm waterline)
    double deck_height_above_waterline; // m, flight deck above the waterline
    double spot_x;                      // m, landing spot forward of the CG (body x)
    double spot_y;                      // m, landing spot to starboard of the CG (body y)
};

// Type 22 Batch 2 defaults (note section 7).
inline constexpr ShipHullData type22_batch2{
    // E: LOA 146.5 m (T, Wikipedia mirrors) x 0.93, the HALIFAX-class Lpp/LOA ratio 124.5/134.1.
    .length = 136.0,
    // T: 14.8 m for all batches (Wikipedia mirrors); maximum beam, waterline beam somewhat less.
    .beam = 14.8,
    // E: quoted 6.4 m (T) probably includes the sonar dome; 4,800 t on 136 x 14.8 m needs
    //    Cb*T = 2.33 m, so T = 5.0 m with Cb = 0.47 (note section 5 consistency check).
    .draught = 5.0,
    // D: from displacement 4,800 t (T), L, B0 and T above.
    .block_coefficient = 0.47,
    // D: IMO weather-criterion formula T = 2 C B / sqrt(GM), C = 0.373 + 0.023 B/d - 0.043 L/100,
    //    with GM = 1.2 m (E: frigate range 0.9-1.5 m) -> 10.3 s (note section 3.2).
    .roll_period = 10.3,
    // E: 0.05 (no fins, low speed) to 0.2 (active fins at speed); Type 22 has fin stabilisers (P).
    .roll_damping_ratio = 0.10,
    // E: Froude-Krylov and diffraction moments partly cancel, so r < 1 (note section 3.5).
    .roll_effective_slope = 0.75,
    // E: hull follows half the lateral particle displacement along its length (note section 3.6).
    .yaw_factor = 0.5,
    // E: DTMB 5415 has KG - T = 1.4 m (T, SIMMAN 2008), scaled to the smaller ship.
    .cg_height_above_waterline = 1.0,
    // P (via the thesis digest): Booij 2005, NLR presentation, as used in Van Hoydonck 2006.
    .deck_height_above_waterline = 4.71,
    // E: spot ~13 m from the transom of a 146.5 m ship, CG ~3 m aft of midships (-50 m for Batch 1).
    .spot_x = -55.0,
    // E: centreline.
    .spot_y = 0.0,
};

// IMO weather-criterion roll period (IMO A.749(18) section 3.2; NetSSE rollCF), s:
// T_phi = 2 C B / sqrt(GM), C = 0.373 + 0.023 B/d - 0.043 L/100 (B, d, L, GM in m).
double imo_roll_period(double beam, double draught, double waterline_length, double metacentric_height);

}  // namespace rotorsim::ship
