// The events file's syntax (master/events_file.hpp): every verb, comments, and one error per
// mistake, each naming the file and the line.
#include <gtest/gtest.h>

#include "master/events_file.hpp"
#include "master/model_description.hpp"

using namespace rotorsim::master;

namespace {

// The message of the InputError parsing `text` throws ("" if none).
std::string events_error(const std::string& text) {
    try {
        parse_events(text, "ev.events");
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

}  // namespace

TEST(EventsFile, ReadsEveryVerbWithCommentsAndBlankLines) {
    auto ev = parse_events("# a manoeuvre\n"
                           "\n"
                           "at 1.0 set Comp.var 0.5   # trim\n"
                           "  at 2 step Comp.var 0.02\n"
                           "at 2 ramp Comp.var 0.1 rate 0.05\n"
                           "at 3 ramp x -1 duration 4\n"
                           "at 3 ramp x 1 until 3.5\n"
                           "at 5 doublet Comp.var width 0.5 amplitude 0.02\n"
                           "at 5 3211 Comp.var amplitude -0.02 width 0.3\n"
                           "at 10 sweep Comp.var amplitude 0.01 from 0.1 to 2 Hz duration 30\n"
                           "at 10\tsweep v amplitude 1 from 1 Hz to 3 duration 2 law linear\n"
                           "at 1e1 set flag true\n",
                           "ev.events");
    ASSERT_EQ(ev.size(), 10u);
    EXPECT_EQ(ev[0].line, 3);
    EXPECT_EQ(ev[0].verb, "set");
    EXPECT_EQ(ev[0].time, 1.0);
    EXPECT_EQ(ev[0].target, "Comp.var");
    EXPECT_EQ(ev[0].value_text, "0.5");
    EXPECT_EQ(ev[1].signal.shape, SignalShape::Step);
    EXPECT_EQ(ev[1].signal.amplitude, 0.02);
    EXPECT_EQ(ev[1].signal.start, 2);
    EXPECT_EQ(ev[2].signal.shape, SignalShape::Ramp);
    EXPECT_DOUBLE_EQ(ev[2].signal.duration, 2);  // 0.1 / 0.05
    EXPECT_EQ(ev[3].signal.duration, 4);
    EXPECT_EQ(ev[3].signal.amplitude, -1);
    EXPECT_EQ(ev[4].signal.duration, 0.5);  // until 3.5
    EXPECT_EQ(ev[5].signal.shape, SignalShape::Doublet);
    EXPECT_EQ(ev[5].signal.amplitude, 0.02);
    EXPECT_EQ(ev[5].signal.duration, 0.5);
    EXPECT_EQ(ev[6].signal.shape, SignalShape::M3211);
    EXPECT_EQ(ev[6].signal.amplitude, -0.02);
    EXPECT_EQ(ev[7].signal.shape, SignalShape::Sweep);
    EXPECT_EQ(ev[7].signal.f0, 0.1);
    EXPECT_EQ(ev[7].signal.f1, 2);
    EXPECT_EQ(ev[7].signal.duration, 30);
    EXPECT_EQ(ev[7].signal.law, SweepLaw::Exponential);  // the default
    EXPECT_EQ(ev[8].signal.law, SweepLaw::Linear);
    EXPECT_EQ(ev[8].signal.f0, 1);
    EXPECT_EQ(ev[9].time, 10);
    EXPECT_EQ(ev[9].line, 12);
}

TEST(EventsFile, EachMistakeIsOneErrorNamingTheFileAndLine) {
    const std::pair<const char*, const char*> cases[] = {
        {"at 1 stp u 1", "ev.events: line 2: unknown verb \"stp\""},
        {"when 1 step u 1", "ev.events: line 2: unknown keyword \"when\""},
        {"at 1,5 step u 1", "ev.events: line 2: the time after \"at\": \"1,5\" is not a number"},
        {"at 1 step u 0x1", "ev.events: line 2: the step's change: \"0x1\" is not a number"},
        {"at 1 step u INF", "ev.events: line 2: the step's change: \"INF\" is not a finite number"},
        {"at 1 step u", "ev.events: line 2: missing the step's change"},
        {"at 1 step u 1 2", "ev.events: line 2: unexpected \"2\" after the step's change"},
        {"at 1 set u", "ev.events: line 2: missing the value after the variable"},
        {"at 1 set u 1 2", "ev.events: line 2: unexpected \"2\" after the value"},
        {"at 1", "ev.events: line 2: missing the verb"},
        {"at 1 step", "ev.events: line 2: missing the variable after \"step\""},
        {"at 1 ramp u 1", "ev.events: line 2: ramp needs exactly one of"},
        {"at 1 ramp u 1 rate 1 duration 2", "ev.events: line 2: ramp needs exactly one of"},
        {"at 1 ramp u 1 rate -1", "ev.events: line 2: rate: -1 is not positive"},
        {"at 1 ramp u 1 until 0.5", "ev.events: line 2: until 0.5 is not after the event time 1"},
        {"at 1 doublet u amplitude 1", "ev.events: line 2: doublet needs \"width\""},
        {"at 1 doublet u amplitude 1 width 0", "ev.events: line 2: width: 0 is not positive"},
        {"at 1 doublet u amplitude 1 width 1 width 2", "ev.events: line 2: \"width\" given twice"},
        {"at 1 3211 u amplitude 1 width", "ev.events: line 2: missing the value after \"width\""},
        {"at 1 3211 u amplitude 1 height 1", "ev.events: line 2: unexpected \"height\" (3211 takes amplitude, width)"},
        {"at 1 sweep u amplitude 1 from 1 to 2 Hz", "ev.events: line 2: sweep needs \"duration\""},
        {"at 1 sweep u amplitude 1 from 0 to 2 duration 1", "ev.events: line 2: from (Hz): 0 is not positive"},
        {"at 1 sweep u amplitude 1 from 1 to 2 duration 1 law log", "ev.events: line 2: law \"log\": expected linear "
                                                                    "or exponential"},
        // fuzz_events: the phase 2 pi f T overflowed and the input became NaN.
        {"at 0 sweep u amplitude 1 from 1 to 3 duration 1e308", "ev.events: line 2: sweep of inf cycles: its phase "
                                                                "cannot be computed"},
        {"at 0 sweep u amplitude 1 from 1e9 to 1e9 duration 1e6", "ev.events: line 2: sweep of 1e+15 cycles"},
        // fuzz_events: a pulse edge at t = inf.
        {"at 2 doublet u amplitude 2 width 1.51e308", "ev.events: line 2: width 1.51e+308: the doublet would end after "
                                                      "the largest representable time"},
    };
    for (const auto& [line, expected] : cases) {
        std::string msg = events_error(std::string("at 0 set u 1  # fine\n") + line + "\nat 3 step u 1\n");
        EXPECT_EQ(msg.rfind(expected, 0), 0u) << line << "\n  gave: " << msg;
        EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
    }
}

TEST(EventsFile, AMissingFileIsAnError) {
    EXPECT_THROW(read_events_file("/nonexistent/x.events"), InputError);
}
