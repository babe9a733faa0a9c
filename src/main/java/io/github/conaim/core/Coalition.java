package io.github.conaim.core;

import java.util.List;

/**
 * CST's coalition: a group of codelets that act together, with an activation of its own. Its
 * activation starts as the mean of its codelets' activations (see {@link #calculateActivation()}).
 */
public class Coalition {

    private volatile List<Codelet> codeletsList;
    private volatile double activation;

    /**
     * @param codeletsList the codelets (the list itself is kept, as CST); may be null
     */
    public Coalition(List<Codelet> codeletsList) {
        this.codeletsList = codeletsList;
        this.activation = calculateActivation();
    }

    /**
     * The mean activation of the codelets now; 0 for none. It does not change {@link #getActivation()}.
     *
     * @return the mean activation
     */
    public double calculateActivation() {
        List<Codelet> list = codeletsList;
        if (list == null || list.isEmpty()) {
            return 0.0;
        }
        double sum = 0.0;
        int n = 0;
        for (Codelet c : list) {
            sum += c.getActivation();
            n++;
        }
        return n == 0 ? 0.0 : sum / n;
    }

    /** @return the codelets (the list given, live) */
    public List<Codelet> getCodeletsList() {
        return codeletsList;
    }

    /** @param codeletsList the new codelets; the activation is left as it is, as CST */
    public void setCodeletsList(List<Codelet> codeletsList) {
        this.codeletsList = codeletsList;
    }

    /** @return the coalition's activation */
    public double getActivation() {
        return activation;
    }

    /** @param activation the coalition's new activation (not bounded, as CST) */
    public void setActivation(double activation) {
        this.activation = activation;
    }

    /** CST's format: {@code Coalition [activation=..., codeletsList=[...]]}, at most 10 codelets. */
    @Override
    public String toString() {
        final int maxLen = 10;
        List<Codelet> list = codeletsList;
        return "Coalition [activation=" + activation + ", "
                + (list != null ? "codeletsList=" + list.subList(0, Math.min(list.size(), maxLen)) : "") + "]";
    }
}
