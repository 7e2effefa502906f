id: syn-0857
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: t_pose~1-2
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: t_pose
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.16330123594452245, volume: 0.10070625163484175,
  height: 0.9151989562948468}
- {id: 1, label: LEG_B, length: 0.227211781998841, volume: 0.2377713837300549, height: 0.28114807566862354}
- {id: 2, label: LOWBODY, length: 0.07587931405896023, volume: 0.19504751940012205,
  height: 0.6513372472276581}
- {id: 3, label: BODY, length: 0.0162753289912867, volume: 0.016043247013689074, height: 0.7686453576864536}
- {id: 4, label: LEG_A, length: 0.24069788391302396, volume: 0.2134449385299503, height: 0.2686799501867994}
- {id: 5, label: HEAD, length: 0.08612840804811951, volume: 0.12494550527508938, height: 0.8969748858447488}
- {id: 6, label: ARM_A, length: 0.1905060470452462, volume: 0.1120411544162525, height: 0.7879398334676335}
edges:
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 6]
- [3, 5]
- [3, 6]
