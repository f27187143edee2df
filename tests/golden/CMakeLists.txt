# Golden-image tests of the display pipeline (issue: Foundation). Thresholds are exact
# (the defaults) unless a REASON says otherwise: the renderer is deterministic integer
# rasterization plus IEEE double arithmetic, so the same build reproduces every byte.
rasterpipe_add_golden_test(NAME showcase SCENE scenes/showcase.json)
rasterpipe_add_golden_test(NAME showcase-1spp SCENE scenes/showcase.json RENDER_ARGS --samples 1 --width 400)
rasterpipe_add_golden_test(NAME room-clipped-by-every-plane SCENE scenes/foundation/room-clipped-by-every-plane.json)
rasterpipe_add_golden_test(NAME perspective-correct-colours SCENE scenes/foundation/perspective-correct-colours.json)
