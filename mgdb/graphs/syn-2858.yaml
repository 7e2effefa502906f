id: syn-2858
topology: ARM+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+kick_r+lunge_l+hands_on_head
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: kick_r
  left_arm_pose: lunge_l
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: HEAD_UPARM, length: 0.24098902940582195, volume: 0.20269980715663166,
  height: 0.8983529411764706}
- {id: 1, label: BODY, length: 0.01617555165340405, volume: 0.019498607242339833,
  height: 0.7705882352941177}
- {id: 2, label: LOWBODY, length: 0.07326827140728603, volume: 0.17934433254767518,
  height: 0.6588235294117647}
- {id: 3, label: LEG_B, length: 0.22798491275995034, volume: 0.2545532461967002, height: 0.3979084967320261}
- {id: 4, label: ARM_A, length: 0.19573030101703667, volume: 0.09663595457467324,
  height: 0.8516499282639886}
- {id: 5, label: LEG_A, length: 0.24585193375650097, volume: 0.24726805228197987,
  height: 0.26104328523862375}
edges:
- [0, 1]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
