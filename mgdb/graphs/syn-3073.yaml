id: syn-3073
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+squat
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.1887190742577178, volume: 0.09606147934678194, height: 0.8290598290598291}
- {id: 1, label: LEG_B, length: 0.23110278290143446, volume: 0.2713367324318333, height: 0.25008944543828254}
- {id: 2, label: BODY, length: 0.061321395493639, volume: 0.1604965639547772, height: 0.5856410256410256}
- {id: 3, label: HEAD, length: 0.08989091128222006, volume: 0.11623439000960614, height: 0.8607287449392711}
- {id: 4, label: LEG_A, length: 0.23985380406938922, volume: 0.2620261582797606, height: 0.24335664335664325}
- {id: 5, label: ARM_A, length: 0.18911203199559934, volume: 0.09384467597724083,
  height: 0.8294871794871796}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
