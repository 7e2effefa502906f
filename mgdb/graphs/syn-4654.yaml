id: syn-4654
topology: ARM+BODY+BODY_ARM+BODY_LEGS+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 05_02:465
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_02.bvh
  frame: 465
nodes:
- {id: 0, label: ARM_A, length: 0.14292887096405382, volume: 0.09631478490676847,
  height: 0.7713554987212276}
- {id: 1, label: UNLABELED, length: 0.01188943552278241, volume: 0.004698282190574071,
  height: 0.7882352941176471}
- {id: 2, label: HEAD, length: 0.08980295144056603, volume: 0.13573630891205404, height: 0.9}
- {id: 3, label: BODY, length: 0.07852834554534965, volume: 0.13463514902363824, height: 0.6941176470588235}
- {id: 4, label: BODY_ARM, length: 0.20709110708422507, volume: 0.17075319336367642,
  height: 0.6996732026143793}
- {id: 5, label: BODY_LEGS, length: 0.12845944017624852, volume: 0.28365878725590954,
  height: 0.47058823529411764}
- {id: 6, label: LEG_B, length: 0.1575681993556385, volume: 0.09484657172221406, height: 0.15673624288425042}
- {id: 7, label: LEG_A, length: 0.1837316499111359, volume: 0.07935692262516517, height: 0.1666666666666667}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
- [3, 5]
- [4, 5]
- [5, 6]
- [5, 7]
- [6, 7]
