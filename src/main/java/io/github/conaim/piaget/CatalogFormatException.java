package io.github.conaim.piaget;

/**
 * A catalog file that cannot be read or does not hold a valid catalog. The message names the file,
 * the JSON path of the offending element (e.g. {@code $.rows[12].substage}), the field and the value.
 * It is an {@link IllegalArgumentException} so the command line reports it as bad input (exit 2).
 */
public class CatalogFormatException extends IllegalArgumentException {

    private static final long serialVersionUID = 1L;

    private final String source;
    private final String jsonPath;
    private final String field;
    private final String value;

    /**
     * @param source   the file or resource name
     * @param jsonPath the JSON path of the element, or null when the whole file is at fault
     * @param field    the field name, or null
     * @param value    the offending value as JSON text ("&lt;missing&gt;" when absent), or null
     * @param problem  what is wrong
     * @param cause    the underlying error, or null
     */
    public CatalogFormatException(String source, String jsonPath, String field, String value, String problem,
            Throwable cause) {
        super(message(source, jsonPath, field, value, problem), cause);
        this.source = source;
        this.jsonPath = jsonPath;
        this.field = field;
        this.value = value;
    }

    private static String message(String source, String jsonPath, String field, String value, String problem) {
        StringBuilder sb = new StringBuilder(source);
        if (jsonPath != null) {
            sb.append(": ").append(jsonPath);
        }
        sb.append(": ");
        if (field != null) {
            sb.append("field '").append(field).append("' ");
        }
        sb.append(problem);
        if (value != null) {
            sb.append(", got ").append(value);
        }
        return sb.toString();
    }

    /** @return the file or resource name */
    public String source() {
        return source;
    }

    /** @return the JSON path of the offending element, or null */
    public String jsonPath() {
        return jsonPath;
    }

    /** @return the offending field, or null */
    public String field() {
        return field;
    }

    /** @return the offending value as JSON text, or null */
    public String value() {
        return value;
    }
}
