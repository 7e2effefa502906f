id: syn-0815
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+kick_r+hands_on_hips+walk_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: kick_r
  left_arm_pose: hands_on_hips
  right_arm_pose: walk_l
nodes:
- {id: 0, label: LEG_B, length: 0.22621084449989387, volume: 0.2312227074235808, height: 0.39954337899543385}
- {id: 1, label: ARM_B, length: 0.13943139256851067, volume: 0.10458515283842795,
  height: 0.7191780821917809}
- {id: 2, label: BODY, length: 0.07705853390833978, volume: 0.15589519650655023, height: 0.678082191780822}
- {id: 3, label: HEAD, length: 0.08727961486039026, volume: 0.12510917030567684, height: 0.896404109589041}
- {id: 4, label: ARM_A, length: 0.21202347890506845, volume: 0.1700873362445415, height: 0.7252215954875103}
- {id: 5, label: LEG_A, length: 0.25799613525779697, volume: 0.21310043668122272,
  height: 0.2567004169148302}
edges:
- [0, 2]
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [4, 5]
