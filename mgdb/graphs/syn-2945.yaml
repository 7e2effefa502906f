id: syn-2945
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: t_pose~1-2
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: t_pose
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.22907492288504733, volume: 0.2476190476190476, height: 0.27243367935409457}
- {id: 1, label: BODY, length: 0.07932723087791337, volume: 0.2097487814023247, height: 0.6708978328173374}
- {id: 2, label: ARM_B, length: 0.18489989421090874, volume: 0.09508811398575177,
  height: 0.9088235294117647}
- {id: 3, label: LEG_A, length: 0.22525881748554316, volume: 0.23284589426321708,
  height: 0.2771764705882353}
- {id: 4, label: ARM_A, length: 0.1621566343714827, volume: 0.09553805774278214, height: 0.7835854341736695}
- {id: 5, label: HEAD, length: 0.07592146233653788, volume: 0.11608548931383576, height: 0.8820069204152249}
- {id: 6, label: UNLABELED, length: 0.0172507255971659, volume: 0.0008998875140607424,
  height: 0.7019607843137255}
- {id: 7, label: UNLABELED, length: 0.026110312235401015, volume: 0.002174728158980127,
  height: 0.7145098039215687}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [2, 5]
- [4, 5]
- [4, 6]
- [4, 7]
- [6, 7]
