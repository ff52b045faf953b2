// The key queue between the window and ImGui 1.86 (gui/key_event_queue.hpp), which reads the keys'
// state once a frame: no quick tap lost, and every press seen with the keys held when it went
// down. The same with real X input: gui_input_test.sh key-taps.
#include <gtest/gtest.h>

#include <random>
#include <set>
#include <utility>
#include <vector>

#include "gui/key_event_queue.hpp"

using gaittrust::gui::KeyEvent;
using gaittrust::gui::KeyEventQueue;

namespace {

constexpr int kQueueCtrl = 341, kQueueZ = 'Z', kQueueRight = 262;  // GLFW's codes

KeyEvent queue_key(int key, int action) {
  return KeyEvent{KeyEvent::Kind::key, key, 0, action, 0, 0};
}

std::vector<std::pair<int, int>> queue_keys_of(const std::vector<KeyEvent>& frame) {
  std::vector<std::pair<int, int>> out;
  for (const KeyEvent& e : frame) {
    out.emplace_back(e.key, e.action);
  }
  return out;
}

// ImGui 1.86's view of the keys: the state at each frame's end (io.KeysDown), and a key counts as
// pressed in a frame when it is down at its end and was not at the last one's.
struct QueueImGuiKeys {
  std::set<int> down;
  void take(const std::vector<KeyEvent>& frame) {
    for (const KeyEvent& e : frame) {
      if (e.kind == KeyEvent::Kind::key && e.action == KeyEventQueue::kPress) {
        down.insert(e.key);
      } else if (e.kind == KeyEvent::Kind::key && e.action == KeyEventQueue::kRelease) {
        down.erase(e.key);
      }
    }
  }
};

}  // namespace

TEST(KeyEventQueue, ATapIsSplitOverFramesAndOrderIsKept) {
  KeyEventQueue q;
  // `xdotool key ctrl+z` (it releases Ctrl first) then a tap of Right, all in one poll.
  for (const KeyEvent& e :
       {queue_key(kQueueCtrl, 1), queue_key(kQueueZ, 1), queue_key(kQueueCtrl, 0),
        queue_key(kQueueZ, 0), queue_key(kQueueRight, 1), queue_key(kQueueRight, 0)}) {
    q.push(e);
  }
  q.push(KeyEvent{KeyEvent::Kind::character, 0, 0, 0, 0, 'a'});
  using V = std::vector<std::pair<int, int>>;
  EXPECT_EQ(queue_keys_of(q.take_frame()), (V{{kQueueCtrl, 1}}));
  EXPECT_EQ(queue_keys_of(q.take_frame()), (V{{kQueueZ, 1}}));  // with Ctrl down
  EXPECT_EQ(queue_keys_of(q.take_frame()), (V{{kQueueCtrl, 0}, {kQueueZ, 0}, {kQueueRight, 1}}));
  const auto last = q.take_frame();
  ASSERT_EQ(last.size(), 2u);
  EXPECT_EQ(last[0].key, kQueueRight);
  EXPECT_EQ(last[1].character, 'a');
  EXPECT_TRUE(q.empty());
  // Repeats and characters change no state: they go with the press they follow.
  q.push(queue_key(kQueueRight, 1));
  q.push(queue_key(kQueueRight, 2));
  q.push(KeyEvent{KeyEvent::Kind::character, 0, 0, 0, 0, 'b'});
  q.push(queue_key(kQueueRight, 2));
  EXPECT_EQ(q.take_frame().size(), 4u);
}

// The lost Ctrl+Z of gui_input_key-taps under load (the probe's key_event lines): Ctrl's press
// came in one poll and was fed in its own frame, then Z's press, Ctrl's release and Z's release
// came in the next poll; Z's press and Ctrl's release were fed in one frame, so ImGui saw Z go
// down with Ctrl up, and no Undo.
TEST(KeyEventQueue, AChordWhoseModifierCameAPollEarlierKeepsItsModifier) {
  KeyEventQueue q;
  QueueImGuiKeys imgui;
  q.push(queue_key(kQueueCtrl, 1));
  imgui.take(q.take_frame());
  for (const KeyEvent& e :
       {queue_key(kQueueZ, 1), queue_key(kQueueCtrl, 0), queue_key(kQueueZ, 0)}) {
    q.push(e);
  }
  bool z_seen = false;
  while (!q.empty()) {
    const std::set<int> before = imgui.down;
    imgui.take(q.take_frame());
    if (imgui.down.count(kQueueZ) && !before.count(kQueueZ)) {
      z_seen = true;
      EXPECT_TRUE(imgui.down.count(kQueueCtrl)) << "Z seen pressed without Ctrl";
    }
  }
  EXPECT_TRUE(z_seen);
  EXPECT_TRUE(imgui.down.empty());
}

// Any keys pressed and released in any order, in polls of any size, frames taken between polls
// and while events wait: every event is handed over once, in order, and every press is seen by
// ImGui as a press, with exactly the keys held just after it went down.
TEST(KeyEventQueue, EveryPressIsSeenWithTheKeysHeldWhenItWentDown) {
  std::mt19937 rng(20261222);
  const std::vector<int> keys{kQueueCtrl, 340 /* shift */, kQueueZ, kQueueRight, 'A'};
  for (int run = 0; run < 2000; ++run) {
    // A sequence as the window would receive it: a press only of a key up, a release of one down,
    // repeats of one down, characters.
    std::vector<KeyEvent> sent;
    std::vector<std::set<int>> held_after;  // the true state after each event sent
    std::set<int> held;
    for (int i = 0; i < 12; ++i) {
      const int key = keys[rng() % keys.size()];
      const int roll = static_cast<int>(rng() % 10);
      if (roll == 0) {
        sent.push_back(KeyEvent{KeyEvent::Kind::character, 0, 0, 0, 0, 'x'});
      } else if (held.count(key)) {
        sent.push_back(queue_key(key, roll < 3 ? 2 : KeyEventQueue::kRelease));
      } else {
        sent.push_back(queue_key(key, KeyEventQueue::kPress));
      }
      QueueImGuiKeys step{held};
      step.take({sent.back()});
      held = step.down;
      held_after.push_back(held);
    }
    KeyEventQueue q;
    QueueImGuiKeys imgui;
    std::size_t pushed = 0, handed = 0;
    while (handed < sent.size()) {
      // A poll of 0-4 events, then a frame.
      for (std::size_t n = rng() % 5; n > 0 && pushed < sent.size(); --n) {
        q.push(sent[pushed++]);
      }
      const std::set<int> before = imgui.down;
      const std::vector<KeyEvent> frame = q.take_frame();
      imgui.take(frame);
      for (const KeyEvent& e : frame) {
        ASSERT_LT(handed, sent.size());
        ASSERT_EQ(queue_keys_of({e}), queue_keys_of({sent[handed]})) << "run " << run;
        const bool press = e.kind == KeyEvent::Kind::key && e.action == KeyEventQueue::kPress;
        if (press) {
          EXPECT_FALSE(before.count(e.key)) << "run " << run << ": a press not seen";
          EXPECT_EQ(imgui.down, held_after[handed]) << "run " << run << ": event " << handed;
        }
        if (e.kind == KeyEvent::Kind::key && e.action == KeyEventQueue::kRelease) {
          EXPECT_FALSE(imgui.down.count(e.key)) << "run " << run << ": a release not seen";
        }
        ++handed;
      }
    }
    EXPECT_TRUE(q.empty());
    EXPECT_EQ(imgui.down, held);
  }
}
