id: syn-1708
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: a_pose~1-1
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: a_pose
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.1805472867966654, volume: 0.0976683210038393, height: 0.8027295285359802}
- {id: 1, label: BODY, length: 0.07980757395340646, volume: 0.21284764491057215, height: 0.6605235042735041}
- {id: 2, label: LEG_B, length: 0.23775457756793325, volume: 0.23157599026126044,
  height: 0.26430694908955765}
- {id: 3, label: HEAD, length: 0.10106541903831699, volume: 0.11817585916284298, height: 0.8903133903133903}
- {id: 4, label: LEG_A, length: 0.2438685710106806, volume: 0.2366326435059463, height: 0.26542177629134134}
- {id: 5, label: ARM_A, length: 0.15695657163299725, volume: 0.10309954115553892,
  height: 0.7095660749506902}
edges:
- [0, 1]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
