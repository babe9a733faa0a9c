package io.github.conaim.piaget;

import java.util.Objects;

/**
 * One of the thesis's Tables 5.1-5.11: its number, the heading printed above it, the ability it
 * belongs to and its caption.
 *
 * @param table   the table number, e.g. "5.7"
 * @param heading the heading over the table, e.g. "Perceptual constancy - Constancy of form"
 * @param ability the ability
 * @param caption the caption under the table
 */
public record CatalogTable(String table, String heading, Ability ability, String caption) {

    /** Checks that no part is null. */
    public CatalogTable {
        Objects.requireNonNull(table, "table");
        Objects.requireNonNull(heading, "heading");
        Objects.requireNonNull(ability, "ability");
        Objects.requireNonNull(caption, "caption");
    }
}
