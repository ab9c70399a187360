package net.sf.jaer.chip;

import net.sf.jaer.event.BasicEvent;

/**
 * Stand-in for jAER 3.3 {@code net.sf.jaer.chip.EventExtractor2D} (address mapping part only; the raw-packet
 * methods of the real interface are left out). Implement it in tests by subclassing {@link TypedEventExtractor}
 * (that compiles against real jAER too).
 */
public interface EventExtractor2D<E extends BasicEvent> {

    byte getTypeFromAddress(int addr);

    int getTypemask();

    byte getTypeshift();

    short getXFromAddress(int addr);

    int getXmask();

    byte getXshift();

    short getYFromAddress(int addr);

    int getYmask();

    byte getYshift();

    void setTypemask(int typemask);

    void setTypeshift(byte typeshift);

    void setXmask(int xmask);

    void setXshift(byte xshift);

    void setYmask(int ymask);

    void setYshift(byte yshift);

    boolean isFlipx();

    void setFlipx(boolean flipx);

    boolean isFlipy();

    void setFlipy(boolean flipy);

    boolean isFliptype();

    void setFliptype(boolean fliptype);

    boolean matchesAddress(int addr1, int addr2);

    /** The address jAER stores for a cell: (x &lt;&lt; xshift) | (y &lt;&lt; yshift) | (type &lt;&lt; typeshift), after the flips. */
    int getAddressFromCell(int x, int y, int type);

    AEChip getChip();

    void setChip(AEChip chip);
}
