id: syn-1270
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+lunge_l+hands_on_hips+walk_r
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: lunge_l
  left_arm_pose: hands_on_hips
  right_arm_pose: walk_r
nodes:
- {id: 0, label: ARM_B, length: 0.16317687512629, volume: 0.10347803572969708, height: 0.6356150283067421}
- {id: 1, label: BODY, length: 0.08217725494754288, volume: 0.1738154828687322, height: 0.650186567164179}
- {id: 2, label: HEAD, length: 0.07319291443676545, volume: 0.12410459998273927, height: 0.8945273631840797}
- {id: 3, label: LEG_B, length: 0.2520364745269513, volume: 0.24889962889445066, height: 0.2672005824535857}
- {id: 4, label: ARM_A, length: 0.19436756609345915, volume: 0.164408388711487, height: 0.7168843283582089}
- {id: 5, label: UNLABELED, length: 0.012470280642518615, volume: 0.006041253128506084,
  height: 0.5273631840796019}
- {id: 6, label: LEG_A, length: 0.22257863422647256, volume: 0.17925261068438766,
  height: 0.267891312667432}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
- [4, 5]
- [4, 6]
- [5, 6]
