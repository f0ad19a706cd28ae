"""Throughput ratios within each round of a peer benchmark (peer_triaxial.sh, peer_wet.sh).

The host's speed drifts between rounds by up to 2x, and a ratio of the best rounds of two
codes can pair a fast minute of one with a slow minute of the other; the runs of one round
are minutes apart, so their ratio is the steadier statistic.

by_round maps (code, threads, round) to particle-steps per second; a ratio is (code a,
threads a) over (code b, threads b) in every round that has both.
"""


def within_rounds(by_round, a, ta, b, tb):
    """'median M, range LO-HI over N rounds', or None if no round has both runs."""
    rs = sorted(by_round[(a, ta, r)] / by_round[(b, tb, r)]
                for (c, t, r) in by_round if (c, t) == (a, ta) and (b, tb, r) in by_round)
    if not rs:
        return None
    m = len(rs)
    median = rs[m // 2] if m % 2 else 0.5 * (rs[m // 2 - 1] + rs[m // 2])
    return "median %.2f, range %.2f-%.2f over %d rounds" % (median, rs[0], rs[-1], m)


def print_within_rounds(by_round, lines):
    """lines: (label, (a, ta, b, tb)); prints those that some round has."""
    out = [(label, within_rounds(by_round, *args)) for label, args in lines]
    if any(v for _, v in out):
        print()
        print("ratios within each round:")
        for label, v in out:
            if v:
                print("  %s: %s" % (label, v))
