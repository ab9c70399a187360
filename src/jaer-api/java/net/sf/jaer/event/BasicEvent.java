package net.sf.jaer.event;

import com.jogamp.opengl.GL2;
import com.jogamp.opengl.GLAutoDrawable;

/**
 * Stand-in for jAER 3.3 {@code net.sf.jaer.event.BasicEvent}: a mutable, reusable event (packets preallocate and
 * recycle event objects). Timestamps are in us; for DAVIS cameras x is already mirrored by the extractor and y
 * points up.
 */
@SuppressWarnings("rawtypes")
public class BasicEvent implements Comparable {

    public static final int SPECIAL_EVENT_BIT_MASK = 0x80000000;

    public int timestamp;
    public int address;
    public short x;
    public short y;
    public byte source;
    private boolean filteredOut;
    private boolean special;

    public BasicEvent() {
    }

    public BasicEvent(int t) {
        timestamp = t;
    }

    public BasicEvent(int timestamp, int address) {
        this.timestamp = timestamp;
        this.address = address;
    }

    public BasicEvent(int timestamp, short x, short y) {
        this.timestamp = timestamp;
        this.x = x;
        this.y = y;
    }

    public boolean isSpecial() {
        return special;
    }

    public void setSpecial(boolean yes) {
        special = yes;
        address = yes ? (address | SPECIAL_EVENT_BIT_MASK) : (address & ~SPECIAL_EVENT_BIT_MASK);
    }

    /** Copies all fields including the filteredOut flag. */
    public void copyFrom(BasicEvent e) {
        timestamp = e.timestamp;
        address = e.address;
        x = e.x;
        y = e.y;
        source = e.source;
        special = e.special;
        filteredOut = e.filteredOut;
    }

    public void reset() {
        timestamp = 0;
        address = 0;
        x = 0;
        y = 0;
        source = 0;
        special = false;
        filteredOut = false;
    }

    public int getNumCellTypes() {
        return 1;
    }

    public int getType() {
        return 1;
    }

    public final int getTimestamp() {
        return timestamp;
    }

    public final void setTimestamp(int timestamp) {
        this.timestamp = timestamp;
    }

    public int getAddress() {
        return address;
    }

    public void setAddress(int address) {
        this.address = address;
    }

    public final short getX() {
        return x;
    }

    public final void setX(short x) {
        this.x = x;
    }

    public final short getY() {
        return y;
    }

    public final void setY(short y) {
        this.y = y;
    }

    public void draw(GLAutoDrawable drawable) {
        GL2 gl = drawable.getGL().getGL2();
        gl.glColor3f(1, 1, 1);
        gl.glRectf(x, y, x + 1, y + 1);
    }

    public boolean isFilteredOut() {
        return filteredOut;
    }

    public void setFilteredOut(boolean filteredOut) {
        this.filteredOut = filteredOut;
    }

    /** Equal when x, y, timestamp and special match (filteredOut is ignored), as in jAER. */
    @Override
    public boolean equals(Object obj) {
        if (this == obj) {
            return true;
        }
        if (!(obj instanceof BasicEvent)) {
            return false;
        }
        BasicEvent o = (BasicEvent) obj;
        return x == o.x && y == o.y && timestamp == o.timestamp && special == o.special;
    }

    @Override
    public int hashCode() {
        int h = 7;
        h = 89 * h + timestamp;
        h = 89 * h + x;
        h = 89 * h + y;
        return 89 * h + (special ? 1 : 0);
    }

    @Override
    public int compareTo(Object t) {
        if (!(t instanceof BasicEvent)) {
            return 1;
        }
        if (hashCode() == t.hashCode()) {
            return 0;
        }
        return timestamp - ((BasicEvent) t).timestamp;
    }

    @Override
    public String toString() {
        return String.format("%s: timestamp=%,d address=0x%X x=%d y=%d special=%s filteredOut=%s",
                getClass().getSimpleName(), timestamp, address, x, y, special, filteredOut);
    }
}
