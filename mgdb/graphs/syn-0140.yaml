id: syn-0140
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: wave_r+squat
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: wave_r
  leg_pose: squat
nodes:
- {id: 0, label: LEG_B, length: 0.24388839433056694, volume: 0.2598068799034399, height: 0.22096908939014195}
- {id: 1, label: ARM_B, length: 0.19578293620865944, volume: 0.10259505129752565,
  height: 0.7917833800186741}
- {id: 2, label: LOWBODY, length: 0.06900103186111226, volume: 0.18980084490042246,
  height: 0.5396825396825397}
- {id: 3, label: LEG_A, length: 0.23641836573273148, volume: 0.2510561255280628, height: 0.22096908939014195}
- {id: 4, label: BODY, length: 0.01579633793579885, volume: 0.013427881713940855,
  height: 0.6684303350970017}
- {id: 5, label: HEAD, length: 0.0786414871192354, volume: 0.1044055522027761, height: 0.8008314436885865}
- {id: 6, label: ARM_A, length: 0.16047144681189573, volume: 0.07890766445383224,
  height: 0.6040211640211639}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [4, 5]
- [4, 6]
- [5, 6]
