package io.github.imusteadicam.io;

import java.lang.invoke.MethodHandles;
import java.lang.invoke.VarHandle;
import java.nio.ByteOrder;

/**
 * int, long and short views of a byte[] for the per-event decode and encode loops: each access is one
 * intrinsic load or store, where a heap ByteBuffer's absolute get/put costs range and scope checks
 * per call on JDK 17 (measured: a quarter of the AEDAT-2 reader's time).
 */
public final class ByteViews {
    public static final VarHandle INT_BE = MethodHandles.byteArrayViewVarHandle(int[].class, ByteOrder.BIG_ENDIAN);
    public static final VarHandle INT_LE = MethodHandles.byteArrayViewVarHandle(int[].class, ByteOrder.LITTLE_ENDIAN);
    public static final VarHandle LONG_LE = MethodHandles.byteArrayViewVarHandle(long[].class, ByteOrder.LITTLE_ENDIAN);
    public static final VarHandle SHORT_LE = MethodHandles.byteArrayViewVarHandle(short[].class, ByteOrder.LITTLE_ENDIAN);

    private ByteViews() {}
}
