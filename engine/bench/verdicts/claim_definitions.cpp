#include "haptic/bench/verdicts/claim_definitions.hpp"

#include <array>
#include <vector>

#include "haptic/errors.hpp"
#include "haptic/hints.hpp"

namespace haptic::bench {
namespace {

using T = ClaimTest;

// Quotes are the seed's words (shared/seeds/000_c3e7e249dc5336de.txt), cut
// to the part the measure reads.
constexpr std::array kDefinitions{
    ClaimDefinition{"stable", "stable", "the haptic interaction became stable even when the stiffness was increased "
                    "to 10 N/mm", "§V-B, Figs. 5a-b, 6, 9, 10, 11", "stable", T::stable,
                    "the stability classifier's verdict on every contact phase, and no device-limit flag",
                    "the seed judges stability by the position and force traces of a held contact (no growing "
                    "oscillation, no bouncing); a run the device's force limit or a push through the wall decided "
                    "renders no wall, however still it is", ""},
    ClaimDefinition{"unstable", "unstable", "When the stiffness was increased to 5 N/mm, the interaction became "
                    "unstable", "§V-B, Fig. 5c-d", "stable", T::unstable,
                    "the stability classifier's verdict: not stable (bouncing, growing, limit cycle or chatter)",
                    "Fig. 5c-d shows contact losses and a growing oscillation of the plain spring above k_p", ""},
    ClaimDefinition{"displayed_stiffness", "k_d -> k_de", "the displayed stiffness approaches the desired stiffness "
                    "within a few in-contact interaction cycles", "§V-B, Fig. 6c; §VII-B, Figs. 9c, 10c",
                    "displayed_stiffness", T::near,
                    "force over penetration from the original boundary at the deepest point of each pressing path "
                    "(seed §III, f1/(x0 - x2)), the median of the last five paths",
                    "§III defines k_d from the original boundary; the last paths are what the hand feels once "
                    "the offset has had its cycles",
                    "the offset grows by one encoder count of (k_p - k_v) per path and a contact that ends takes it "
                    "with it; the first path's offset is set by the impact, not the hold (docs/mechanisms.md 1, 2, 4, 7)"},
    ClaimDefinition{"cycles_to_converge", "k_d in a few cycles", "the displayed stiffness approaches the desired "
                    "stiffness within a few in-contact interaction cycles", "§V-B, Fig. 6c", "cycles_to_converge",
                    T::at_most, "in-contact interaction cycles until k_d stays within 10 % of k_de",
                    "\"a few\" read as at most the row's number of cycles (Fig. 6c shows the convergence)",
                    "even the most favourable hand needs ln(k_de/k_v)/ln(k_p/k_v) cycles, 6-14 at 3-10 N/mm, and "
                    "a hand that eases off below the offset resets it (docs/mechanisms.md 1, 2)"},
    ClaimDefinition{"sfa_rate_hardness", "H_R = k_v", "the rate-hardness is equal to the chosen low value of "
                    "stiffness", "§V-B, Fig. 6d", "first_touch_rate_hardness", T::near,
                    "eq. 6 on the first pressing path of the run's first contact",
                    "eq. 6 is about the first pressing path after contact; later contacts are reported apart "
                    "(recontacts, recontact_rate_hardness)", ""},
    ClaimDefinition{"first_touch_rate_hardness", "first-touch H_R = k_de", "the initial rate of change of force "
                    "versus initial rate of change of velocity is equal to 3 N/mm and 5N/mm", "§VII-B, Figs. 9d, "
                    "10d; eq. 6", "first_touch_rate_hardness", T::near,
                    "eq. 6 on the first pressing path of the run's first contact",
                    "eq. 6 is about the first pressing path after contact; the mean over every contact mixed in "
                    "the bounces, which extended SFA renders at k_v (docs/mechanisms.md 5)", ""},
    ClaimDefinition{"boundary_shift", "boundary shift", "this shifting of boundary when interacting with a VE of "
                    "3 N/mm was 0.7 mm and when interacting with a VE of 5 N/mm was 1.2 mm", "§VII-B, eq. 7",
                    "boundary_shift", T::near, "how far outside the original boundary the force reached zero "
                    "when the handle left contact", "eq. 7's shifted boundary is where the extended release "
                    "line meets zero force", "the shift is f_i (1/k_v - 1/k_de) for the force f_i at the end of "
                    "the pressing path, so it follows the hand's press, not the wall (docs/mechanisms.md 3)"},
    ClaimDefinition{"smooth_exit", "smooth exit", "we extend the releasing trajectory to the x-intercept for "
                    "making a smooth force transition", "§VI, eq. 7", "exit_force_jump", T::at_most,
                    "the force that drops to zero in one tick when the handle leaves contact",
                    "the seed contrasts it with plain SFA's jump by the whole offset", ""},
    ClaimDefinition{"sfa_exit_jump", "exit jumps", "there will be a sudden jump in force from some finite value to "
                    "zero as soon as the HIP exits the VE", "§VI", "exit_force_jump", T::at_least,
                    "the force that drops to zero in one tick when the handle leaves contact",
                    "plain SFA drops its offset at the boundary",
                    "the offset is small when it grows by one count per path, so its jump is small too "
                    "(docs/mechanisms.md 1)"},
    ClaimDefinition{"displayed_stiffness_axis", "k_d per axis", "The displayed stiffness for both the decoupled "
                    "axis were close to desired stiffness of 5 N/mm", "§VII-B, Figs. 11d-e", "displayed_stiffness_x",
                    T::near, "k_d of the pressing paths along one world axis (the row names displayed_stiffness_x "
                    "or _z)", "Fig. 11 shows x and z apart", "as for k_d (docs/mechanisms.md 1, 2, 7)"},
    ClaimDefinition{"ranked", "walls told apart", "users could accurately discriminate between four VWs of "
                    "different stiffness (0.5, 2, 3.5, 5 N/mm)", "§VIII-B, Table I; §IX",
                    "objects.first_touch_rate_hardness", T::ranked,
                    "the per-wall values in the order of the walls' desired stiffness, each above the one before "
                    "by more than a Weber fraction of 22 %",
                    "a ranking a person makes needs differences a person can feel: with a stylus there is no "
                    "skin deformation cue, so compliance discrimination rests on force and displacement, 22 % "
                    "(Tan et al. 1995); 15 % with skin cues (Bergmann Tiest & Kappers 2009)",
                    "in contact every wall is the k_v line plus an offset that barely grows, so the walls' k_d "
                    "differ by about 1 % (docs/mechanisms.md 1, 7)"},
    ClaimDefinition{"no_vibration", "no felt vibration", "none of them experienced any additional vibrations in "
                    "P_SFA compared to P_NC", "§VIII-B", "felt_vibration", T::at_most,
                    "the rms of the applied force between 20 Hz and the servo Nyquist frequency (docs/metrics.md)",
                    "0.01 N rms is the detection threshold of a stylus in a pen grip at the band's edge "
                    "(Israr, Choi & Tan 2006)", ""},
    ClaimDefinition{"only_sfa_displays", "only SFA >= 3 N/mm", "In our best knowledge there is no other approach "
                    "that can display rate-hardness and displayed stiffness of 3 N/mm or greater using Phantom "
                    "Premium 1.5", "§IX", "displayed_stiffness", T::only_family,
                    "per stabilizer: some cell at K >= 3 N/mm stable, with first-touch H_R and k_d >= 3 N/mm; the "
                    "claim holds when those stabilizers are some of the SFA forms and nothing else",
                    "the conclusion compares approaches on one device; it needs both measures at once, on a "
                    "stably rendered wall",
                    "the plain spring renders 3 N/mm stably for a light hand at the flat surface's landing "
                    "speed, while SFA's k_d stays near k_v (docs/mechanisms.md 1, 7)"},
};

}  // namespace

std::span<const ClaimDefinition> claim_definitions() { return kDefinitions; }

const ClaimDefinition& claim_definition(const std::string& id, const std::string& where) {
  std::vector<std::string> ids;
  for (const auto& d : kDefinitions) {
    if (id == d.id) return d;
    ids.emplace_back(d.id);
  }
  std::string list;
  for (const auto& i : ids) list += (list.empty() ? "" : ", ") + i;
  throw Error(where + ": unknown claim definition \"" + id + "\"" + did_you_mean(id, ids) + " (known: " + list + ")");
}

std::string claim_definitions_markdown() {
  std::string out = "| id | the seed's words | where | measure | why that measure | where it fails |\n"
                    "| --- | --- | --- | --- | --- | --- |\n";
  for (const auto& d : kDefinitions)
    out += std::string("| `") + d.id + "` | \"" + d.seed_words + "\" | " + d.where + " | `" + d.metric + "`: " +
           d.measure + " | " + d.why + " | " + (*d.mechanism ? d.mechanism : "-") + " |\n";
  return out;
}

}  // namespace haptic::bench
