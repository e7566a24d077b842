// The viewer's scene area (tools/viewer/scene_area.h): the box outside which the opaque panels cover every pixel.
// The viewer draws the scene only there, so the box must never leave out a pixel that shows.
#include <gtest/gtest.h>

#include "viewer/scene_area.h"

namespace lampa::viewer {
namespace {

VkRect2D box(std::vector<glm::vec4> opaque, VkExtent2D e = {1280, 720}) { return uncoveredBox(e, opaque); }

void expectBox(const VkRect2D& r, int x, int y, unsigned w, unsigned h) {
    EXPECT_EQ(r.offset.x, x);
    EXPECT_EQ(r.offset.y, y);
    EXPECT_EQ(r.extent.width, w);
    EXPECT_EQ(r.extent.height, h);
}

TEST(SceneArea, NoPanelsIsTheWholeWindow) { expectBox(box({}), 0, 0, 1280, 720); }

// The viewer's two docked side panels: the gap between them, one pixel wider on each side.
TEST(SceneArea, DockedSidePanelsLeaveTheGapBetweenThem) {
    expectBox(box({{0, 0, 340, 720}, {940, 0, 1280, 720}}), 339, 0, 602, 720);
}

// Panels that stop short of an edge (the old 10-pixel margins), folded to their title bars or shorter than the
// window leave the scene showing around them: nothing is cut.
TEST(SceneArea, PanelsThatLeaveAStripShowingCutNothing) {
    expectBox(box({{10, 10, 350, 710}, {930, 10, 1270, 710}}), 0, 0, 1280, 720);
    expectBox(box({{0, 0, 340, 20}, {940, 0, 1280, 20}}), 0, 0, 1280, 720);
    expectBox(box({{0, 0, 340, 700}}), 0, 0, 1280, 720);
}

// Cuts follow each other: a bar along the top, then a panel overlapping it that now spans the rest of the height;
// one that only meets the bar leaves the row between them in doubt, and so showing.
TEST(SceneArea, CutsFollowEachOther) {
    expectBox(box({{0, 98, 300, 720}, {0, 0, 1280, 100}}), 299, 99, 981, 621);
    expectBox(box({{0, 100, 300, 720}, {0, 0, 1280, 100}}), 0, 99, 1280, 621);
}

// Fractional positions are rounded inwards (a panel covers fewer pixels, never more).
TEST(SceneArea, FractionalEdgesRoundTowardsMoreScene) {
    expectBox(box({{0, 0, 340.5f, 720}}), 339, 0, 941, 720);
}

// Everything covered: one pixel, never an empty render area.
TEST(SceneArea, EverythingCoveredIsOnePixel) {
    const VkRect2D r = box({{0, 0, 1280, 720}});
    EXPECT_EQ(r.extent.width, 1u);
    EXPECT_EQ(r.extent.height, 1u);
}

}  // namespace
}  // namespace lampa::viewer
