id: syn-0133
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_raised_l+knee_raised_l
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_raised_l
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.15494392549921152, volume: 0.10367307998091907,
  height: 0.6494117647058825}
- {id: 1, label: LEG_B, length: 0.26235982414578723, volume: 0.2650659882334234, height: 0.23103154305200327}
- {id: 2, label: BODY, length: 0.07542402466822579, volume: 0.18508506916838924, height: 0.5884967320261437}
- {id: 3, label: HEAD, length: 0.07919380090289788, volume: 0.1113054539672444, height: 0.7756862745098041}
- {id: 4, label: LEG_A, length: 0.23773279181200535, volume: 0.23914771823819367,
  height: 0.3835667600373483}
- {id: 5, label: ARM_A, length: 0.19034563297187232, volume: 0.09572269041183018,
  height: 0.8411764705882353}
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
