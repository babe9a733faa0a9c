package io.github.conaim.app.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;

import org.junit.jupiter.api.Test;

class WordsTest {

    @Test
    void countsAgreeWithTheirNumber() {
        assertEquals("1 complete run", Words.count(1, "complete run"));
        assertEquals("0 runs", Words.count(0, "run"));
        assertEquals("1 configuration", Words.count(1, "configuration"));
        assertEquals("14 configurations", Words.count(14, "configuration"));
        assertEquals("2 training jobs", Words.count(2, "training job"));
        assertEquals("3 test variants", Words.count(3, "test variant"));
    }
}
