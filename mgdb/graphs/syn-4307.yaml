id: syn-4307
topology: ARM*2+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_08:300
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_08.bvh
  frame: 300
nodes:
- {id: 0, label: HEAD_UPARM, length: 0.09666627265793004, volume: 0.14445165476963012,
  height: 0.918997668997669}
- {id: 1, label: ARM_A, length: 0.1449783585566882, volume: 0.08150551589876703, height: 0.7358815426997242}
- {id: 2, label: ARM_B, length: 0.18230940349659527, volume: 0.12744970798182997,
  height: 0.7286756453423121}
- {id: 3, label: BODY_LEGS, length: 0.13476693962443587, volume: 0.344581440622972,
  height: 0.6673312068048911}
- {id: 4, label: LEG_A, length: 0.22220965165221518, volume: 0.1462686567164179, height: 0.23777246145667197}
- {id: 5, label: LEG_B, length: 0.21906937401213553, volume: 0.15574302401038284,
  height: 0.26530005941770646}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 4]
- [3, 5]
- [4, 5]
