id: syn-0141
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: wave_r+kick_r
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: wave_r
  leg_pose: kick_r
nodes:
- {id: 0, label: LEG_B, length: 0.23972663208527306, volume: 0.2446054496771145, height: 0.3722817267121066}
- {id: 1, label: ARM_B, length: 0.19354423459651976, volume: 0.1050559143172153, height: 0.8339538346984361}
- {id: 2, label: HEAD, length: 0.0792529213005645, volume: 0.10930855252795714, height: 0.8345991561181435}
- {id: 3, label: LEG_A, length: 0.2564411750846717, volume: 0.2450779650338636, height: 0.248486516235553}
- {id: 4, label: BODY, length: 0.08358159344366886, volume: 0.1994014805481178, height: 0.6273734177215189}
- {id: 5, label: ARM_A, length: 0.1474534434893022, volume: 0.09655063789573161, height: 0.6972573839662446}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 4]
- [2, 5]
- [3, 4]
- [4, 5]
