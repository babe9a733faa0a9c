package io.github.conaim.piaget.design;

/** How a criterion compares a measured metric with its reference. */
public enum Comparison {
    /** measured &gt; reference. */
    GT(">"),
    /** measured &ge; reference. */
    GE(">="),
    /** measured &lt; reference. */
    LT("<"),
    /** measured &le; reference. */
    LE("<="),
    /** measured == reference (exactly: for counts and flags). */
    EQ("==");

    private final String symbol;

    Comparison(String symbol) {
        this.symbol = symbol;
    }

    /** @return the operator as written, e.g. "&gt;=" */
    public String symbol() {
        return symbol;
    }

    /**
     * @param measured  the measured value
     * @param reference the value it is compared with
     * @return whether the comparison holds (never for NaN)
     */
    public boolean holds(double measured, double reference) {
        return switch (this) {
            case GT -> measured > reference;
            case GE -> measured >= reference;
            case LT -> measured < reference;
            case LE -> measured <= reference;
            case EQ -> measured == reference;
        };
    }
}
