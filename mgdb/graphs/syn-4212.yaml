id: syn-4212
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_06:120
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_06.bvh
  frame: 120
nodes:
- {id: 0, label: ARM_B, length: 0.1708924966945223, volume: 0.10328825245293026, height: 0.5127196433254655}
- {id: 1, label: HEAD, length: 0.06589698726555636, volume: 0.10567488729779899, height: 0.839430894308943}
- {id: 2, label: LEG_B, length: 0.21993591820270292, volume: 0.21453195438875627,
  height: 0.475609756097561}
- {id: 3, label: ARM_A, length: 0.1932045803975682, volume: 0.07637231503579953, height: 0.6364329268292683}
- {id: 4, label: LOWBODY, length: 0.017157276164288627, volume: 0.014717581543357198,
  height: 0.8915989159891599}
- {id: 5, label: BODY, length: 0.10350108806975009, volume: 0.2707504640678865, height: 0.9649122807017545}
- {id: 6, label: LEG_A, length: 0.22941165320561155, volume: 0.2146645452134712, height: 0.5228267667292057}
edges:
- [0, 4]
- [0, 5]
- [1, 3]
- [1, 4]
- [2, 5]
- [2, 6]
- [3, 4]
- [4, 5]
- [5, 6]
