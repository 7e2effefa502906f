id: syn-4619
topology: ARM+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:1545
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 1545
nodes:
- {id: 0, label: LEG_B, length: 0.2852057873012839, volume: 0.1694661067786443, height: 0.21093044263775962}
- {id: 1, label: HEAD_UPARM, length: 0.11083482591476775, volume: 0.19923515296940614,
  height: 0.8963414634146342}
- {id: 2, label: BODY_LEGS, length: 0.17147179423878575, volume: 0.34125674865026995,
  height: 0.6338452273411623}
- {id: 3, label: LEG_A, length: 0.27619582416533045, volume: 0.16451709658068386,
  height: 0.22139599444774935}
- {id: 4, label: ARM_A, length: 0.1562917683798323, volume: 0.1255248950209958, height: 0.7030752916224814}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
