id: syn-0368
topology: ARM+BODY+HEAD_BODY_ARMS+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+lunge_l+hands_on_head+walk_r
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: lunge_l
  left_arm_pose: hands_on_head
  right_arm_pose: walk_r
nodes:
- {id: 0, label: ARM_A, length: 0.16234960890352287, volume: 0.09567804572502349,
  height: 0.6614219114219113}
- {id: 1, label: LEG_B, length: 0.23979115094650005, volume: 0.22909489508299405,
  height: 0.23805623805623805}
- {id: 2, label: BODY, length: 0.08118553199556888, volume: 0.20591919824616348, height: 0.6063973063973065}
- {id: 3, label: HEAD_BODY_ARMS, length: 0.27520795521043184, volume: 0.22439711869715,
  height: 0.8764822134387353}
- {id: 4, label: LEG_A, length: 0.2414657529439764, volume: 0.24491074224866896, height: 0.2533670033670033}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
