id: syn-2503
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c3
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+squat+hands_on_head+wave_r
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: squat
  left_arm_pose: hands_on_head
  right_arm_pose: wave_r
nodes:
- {id: 0, label: UNLABELED, length: 0.022471179658433725, volume: 0.0007922218221101908,
  height: 0.9840686274509803}
- {id: 1, label: ARM_B, length: 0.1804089802709372, volume: 0.10745408714440043, height: 0.7831253713606654}
- {id: 2, label: LEG_B, length: 0.19507676320167436, volume: 0.2636658264314008, height: 0.24729102167182662}
- {id: 3, label: BODY, length: 0.05922701435449728, volume: 0.13042851998559596, height: 0.523109243697479}
- {id: 4, label: HEAD, length: 0.0866526567844634, volume: 0.08505581562837594, height: 0.7638408304498271}
- {id: 5, label: LEG_A, length: 0.19789174458237044, volume: 0.2564638098667627, height: 0.2444356120826709}
- {id: 6, label: HEAD, length: 0.07631191535619317, volume: 0.021966150522146198,
  height: 0.8411764705882353}
- {id: 7, label: ARM_A, length: 0.09403405460646938, volume: 0.09132157003961108,
  height: 0.729779411764706}
- {id: 8, label: LOWARM_A, length: 0.08792569118496117, volume: 0.04285199855959669,
  height: 0.8875432525951558}
edges:
- [0, 1]
- [1, 3]
- [1, 4]
- [1, 7]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 7]
- [4, 6]
- [4, 7]
- [4, 8]
- [6, 7]
- [6, 8]
- [7, 8]
