package io.github.imusteadicam.io.aedat4;

import java.util.Arrays;

/**
 * The writer's list of packets for the trailing FileDataTable, in primitive arrays (about 40 bytes per
 * packet, the only part of a written file that stays in memory until close).
 */
final class Aedat4FileTable {
    long[] byteOffset = new long[256];
    int[] streamId = new int[256];
    private int[] sizeBytes = new int[256];
    long[] numElements = new long[256];
    long[] timestampStartUs = new long[256];
    long[] timestampEndUs = new long[256];
    int size;

    void add(long payloadOffset, int stream, int payloadBytes, long elements, long tStartUs, long tEndUs) {
        if (size == byteOffset.length) {
            int c = size * 2;
            byteOffset = Arrays.copyOf(byteOffset, c);
            streamId = Arrays.copyOf(streamId, c);
            sizeBytes = Arrays.copyOf(sizeBytes, c);
            numElements = Arrays.copyOf(numElements, c);
            timestampStartUs = Arrays.copyOf(timestampStartUs, c);
            timestampEndUs = Arrays.copyOf(timestampEndUs, c);
        }
        byteOffset[size] = payloadOffset;
        streamId[size] = stream;
        sizeBytes[size] = payloadBytes;
        numElements[size] = elements;
        timestampStartUs[size] = tStartUs;
        timestampEndUs[size] = tEndUs;
        size++;
    }

    int size(int i) {
        return sizeBytes[i];
    }
}
