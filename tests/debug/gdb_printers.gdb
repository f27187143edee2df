# Run by run_gdb_test.cmake: gdb -batch -nx -x tests/debug/gdb_printers.gdb gdb_subject
# (from the source directory, so that the documented line below finds the printers).
set pagination off
set confirm off
source tools/gdb/rasterpipe_printers.py
break rasterpipe::clipToFrustum
run
echo ==stage-arguments==\n
print triangle
up
echo ==main-locals==\n
print position
print modelToWorld
print orientation
down
finish
echo ==after-clip==\n
next
print polygon
print polygon.vertices[0]
break gdb_subject.cpp:33
continue
echo ==stage-records==\n
print journey
print fragment
print/r position
kill
quit
