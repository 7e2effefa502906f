id: syn-3170
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+walk_r+walk_l+lunge_l
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: walk_r
  left_arm_pose: walk_l
  right_arm_pose: lunge_l
nodes:
- {id: 0, label: UNLABELED, length: 0.02684013675872912, volume: 0.002490378084672855,
  height: 0.9197530864197532}
- {id: 1, label: ARM_B, length: 0.15738733640845934, volume: 0.09916232737151913,
  height: 0.8684413580246914}
- {id: 2, label: UNLABELED, length: 0.018942620528787795, volume: 0.001056524035921817,
  height: 0.9135802469135803}
- {id: 3, label: LEG_B, length: 0.23728263133435654, volume: 0.24458531431590066,
  height: 0.26699588477366254}
- {id: 4, label: BODY, length: 0.07830025066244826, volume: 0.20941815712021736, height: 0.6730681298582534}
- {id: 5, label: HEAD, length: 0.07685584421139226, volume: 0.1167459059693608, height: 0.9005083514887436}
- {id: 6, label: LEG_A, length: 0.2309985451245019, volume: 0.23145422986944383, height: 0.27195517030032396}
- {id: 7, label: ARM_A, length: 0.17339263497132482, volume: 0.09508716323296355,
  height: 0.670899470899471}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [1, 7]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
- [4, 7]
- [5, 7]
