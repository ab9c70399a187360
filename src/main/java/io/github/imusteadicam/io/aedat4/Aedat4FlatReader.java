package io.github.imusteadicam.io.aedat4;

import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.charset.StandardCharsets;

/**
 * Bounds-checked flatbuffer accessors over a decompressed payload. Hand-written instead of flatc output
 * (no flatc here, and generated readers trust every offset): each offset is checked against the payload
 * size, so a damaged payload gives an {@link Aedat4DataException} instead of garbage or an
 * IndexOutOfBoundsException. The field slots are those of dv-processing's schemas (events.fbs,
 * imu.fbs, trigger.fbs, frame.fbs, IOHeader.fbs, FileDataTable.fbs).
 */
final class Aedat4FlatReader {
    ByteBuffer bb;
    int limit;

    /** Reads {@code a[0, len)}; reuses the ByteBuffer while the array stays the same. */
    Aedat4FlatReader wrap(byte[] a, int len) {
        if (bb == null || bb.array() != a) {
            bb = ByteBuffer.wrap(a).order(ByteOrder.LITTLE_ENDIAN);
        }
        limit = len;
        return this;
    }

    /** The 4-character file identifier that follows the root offset at {@code base}, or "" if too short. */
    String identifier(int base) {
        if (base + 8 > limit) {
            return "";
        }
        byte[] id = new byte[4];
        bb.get(base + 4, id);
        return new String(id, StandardCharsets.ISO_8859_1);
    }

    boolean hasIdentifier(int base, String id) {
        if (base + 8 > limit) {
            return false;
        }
        for (int i = 0; i < 4; i++) {
            if (bb.get(base + 4 + i) != (byte) id.charAt(i)) {
                return false;
            }
        }
        return true;
    }

    /** Absolute position of the root table of a buffer starting at {@code base} (4 when size-prefixed). */
    int root(int base) throws Aedat4DataException {
        check(base, 4, "root offset");
        return table(base + uint(base), "root table");
    }

    /** Validates the table at {@code pos} and its vtable; returns {@code pos}. */
    int table(int pos, String what) throws Aedat4DataException {
        check(pos, 4, what);
        long vt = (long) pos - bb.getInt(pos);
        if (vt < 0 || vt + 4 > limit) {
            throw new Aedat4DataException(what + " at payload byte " + pos + " has its vtable outside the payload");
        }
        int vtSize = bb.getShort((int) vt) & 0xFFFF;
        int tableSize = bb.getShort((int) vt + 2) & 0xFFFF;
        if (vtSize < 4 || (vtSize & 1) != 0 || vt + vtSize > limit || (long) pos + tableSize > limit) {
            throw new Aedat4DataException(what + " at payload byte " + pos + " has a damaged vtable");
        }
        return pos;
    }

    /** Absolute position of field {@code slot} (of {@code size} bytes) of a validated table, 0 if absent. */
    int field(int table, int slot, int size) throws Aedat4DataException {
        int vt = table - bb.getInt(table);
        int vtSize = bb.getShort(vt) & 0xFFFF;
        int o = 4 + 2 * slot;
        if (o + 2 > vtSize) {
            return 0;
        }
        int fo = bb.getShort(vt + o) & 0xFFFF;
        if (fo == 0) {
            return 0;
        }
        check(table + fo, size, "field " + slot);
        return table + fo;
    }

    long longField(int table, int slot, long dflt) throws Aedat4DataException {
        int f = field(table, slot, 8);
        return f == 0 ? dflt : bb.getLong(f);
    }

    int intField(int table, int slot, int dflt) throws Aedat4DataException {
        int f = field(table, slot, 4);
        return f == 0 ? dflt : bb.getInt(f);
    }

    float floatField(int table, int slot) throws Aedat4DataException {
        int f = field(table, slot, 4);
        return f == 0 ? 0f : bb.getFloat(f);
    }

    byte byteField(int table, int slot) throws Aedat4DataException {
        int f = field(table, slot, 1);
        return f == 0 ? 0 : bb.get(f);
    }

    /**
     * The vector that field {@code slot} points to, with elements of {@code elemSize} bytes; returns the
     * absolute position of its length word, or -1 when the field is absent.
     */
    int vector(int table, int slot, int elemSize) throws Aedat4DataException {
        int f = field(table, slot, 4);
        if (f == 0) {
            return -1;
        }
        int v = f + uint(f);
        check(v, 4, "vector length");
        long n = bb.getInt(v) & 0xFFFFFFFFL;
        if (v + 4 + n * elemSize > limit) {
            throw new Aedat4DataException("vector at payload byte " + v + " of " + n + " elements runs past the payload end (" + limit + " bytes)");
        }
        return v;
    }

    /** The table that the offset at {@code pos} (e.g. a vector element) points to, validated. */
    int tableAt(int pos, String what) throws Aedat4DataException {
        return table(pos + uint(pos), what);
    }

    String string(int table, int slot) throws Aedat4DataException {
        int f = field(table, slot, 4);
        if (f == 0) {
            return null;
        }
        int s = f + uint(f);
        check(s, 4, "string length");
        int n = bb.getInt(s);
        if (n < 0 || s + 4L + n > limit) {
            throw new Aedat4DataException("string at payload byte " + s + " runs past the payload end");
        }
        return new String(bb.array(), s + 4, n, StandardCharsets.UTF_8);
    }

    private int uint(int pos) throws Aedat4DataException {
        int u = bb.getInt(pos);
        if (u < 0 || (long) pos + u > limit) {
            throw new Aedat4DataException("offset at payload byte " + pos + " points outside the payload");
        }
        return u;
    }

    private void check(long pos, int size, String what) throws Aedat4DataException {
        if (pos < 0 || pos + size > limit) {
            throw new Aedat4DataException(what + " at payload byte " + pos + " lies outside the payload (" + limit + " bytes)");
        }
    }
}
