id: syn-0926
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: hands_on_hips~1-2
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: hands_on_hips
  seed: 1
  index: 2
  pose: hands_on_hips
  jitter_deg: 10.0
nodes:
- {id: 0, label: LOWARM_A, length: 0.042058073243408496, volume: 0.05862516212710765,
  height: 0.6733091787439615}
- {id: 1, label: ARM_B, length: 0.08013926545373426, volume: 0.09684392563769995,
  height: 0.7692307692307695}
- {id: 2, label: LEG_B, length: 0.2550706725042292, volume: 0.24470384781668827, height: 0.27009222661396565}
- {id: 3, label: LOWBODY, length: 0.028864488612832265, volume: 0.03752702118460873,
  height: 0.7091787439613526}
- {id: 4, label: LOWARM_B, length: 0.0470298837248822, volume: 0.052140077821011675,
  height: 0.6224982746721878}
- {id: 5, label: BODY, length: 0.01988822658210373, volume: 0.018071768266320794,
  height: 0.7608695652173914}
- {id: 6, label: HEAD, length: 0.09226065643567323, volume: 0.1321227842628621, height: 0.891304347826087}
- {id: 7, label: LEG_A, length: 0.2225431692801463, volume: 0.2070903588413316, height: 0.28299008390541575}
- {id: 8, label: ARM_A, length: 0.21214556416299027, volume: 0.1528750540423692, height: 0.720375106564365}
edges:
- [0, 3]
- [0, 4]
- [1, 3]
- [1, 5]
- [2, 4]
- [2, 7]
- [2, 8]
- [3, 4]
- [3, 5]
- [4, 7]
- [4, 8]
- [5, 6]
- [5, 8]
- [6, 8]
- [7, 8]
