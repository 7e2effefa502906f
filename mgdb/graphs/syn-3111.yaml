id: syn-3111
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+squat
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: squat
nodes:
- {id: 0, label: LEG_B, length: 0.2095679541583944, volume: 0.20541792406484663, height: 0.23384615384615384}
- {id: 1, label: ARM_B, length: 0.1954227341606477, volume: 0.1598708681310969, height: 0.6469854469854468}
- {id: 2, label: UNLABELED, length: 0.015680882584840513, volume: 0.005474068355674082,
  height: 0.4632478632478632}
- {id: 3, label: BODY, length: 0.06173709164593123, volume: 0.149975436872763, height: 0.5926739926739926}
- {id: 4, label: HEAD, length: 0.08736166204403682, volume: 0.11109551547477015, height: 0.8607287449392711}
- {id: 5, label: LOWBODY, length: 0.021763789638050847, volume: 0.023650782511053407,
  height: 0.4576923076923077}
- {id: 6, label: ARM_A, length: 0.1933522307847663, volume: 0.15067724050810583, height: 0.6524216524216523}
- {id: 7, label: LEG_A, length: 0.2151136549833322, volume: 0.19383816408168994, height: 0.22294871794871793}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
- [5, 6]
- [5, 7]
- [6, 7]
