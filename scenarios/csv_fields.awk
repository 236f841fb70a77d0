# csv_split(line, f): splits one CSV record (RFC 4180 quoting, no line breaks inside a field) into
# f[1..n] with the quotes removed; returns n. Portable awk (mawk has no FPAT). Used by
# robustness_sweep.sh and sea_state_study.sh on the sweep's summary tables.
function csv_split(line, f,    n, i, c, field, quoted) {
    n = 0; field = ""; quoted = 0
    for (i = 1; i <= length(line); i++) {
        c = substr(line, i, 1)
        if (quoted) {
            if (c == "\"" && substr(line, i + 1, 1) == "\"") { field = field "\""; i++ }
            else if (c == "\"") quoted = 0
            else field = field c
        } else if (c == "\"") quoted = 1
        else if (c == ",") { f[++n] = field; field = "" }
        else if (c != "\r") field = field c
    }
    f[++n] = field
    return n
}
