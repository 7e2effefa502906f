id: syn-1825
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_r+kick_r
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_r
  leg_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.1392647500090349, volume: 0.10030540179423554, height: 0.8391812865497076}
- {id: 1, label: LEG_B, length: 0.23628441757043703, volume: 0.23706814277533883,
  height: 0.4058061821219715}
- {id: 2, label: BODY, length: 0.08174085574252372, volume: 0.19192594006489788, height: 0.691063596491228}
- {id: 3, label: HEAD, length: 0.14468980377900234, volume: 0.12368772666539417, height: 0.9283121597096184}
- {id: 4, label: LEG_A, length: 0.25277347498984937, volume: 0.24890246230196605,
  height: 0.2608771929824562}
- {id: 5, label: ARM_A, length: 0.1452466979091528, volume: 0.09811032639816761, height: 0.8388157894736842}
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
