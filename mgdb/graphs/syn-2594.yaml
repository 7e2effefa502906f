id: syn-2594
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: kick_r~1-0
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: kick_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.23240516780498993, volume: 0.2655894154647001, height: 0.38106973347937206}
- {id: 1, label: ARM_B, length: 0.1731840115193628, volume: 0.08610779741893504, height: 0.9116465863453815}
- {id: 2, label: LOWBODY, length: 0.07688203773056075, volume: 0.193362975816072,
  height: 0.6503661705646114}
- {id: 3, label: LEG_A, length: 0.21999073596442126, volume: 0.22351154972345733,
  height: 0.26548748184226273}
- {id: 4, label: BODY, length: 0.015464265307939916, volume: 0.01800238585836677,
  height: 0.7650602409638555}
- {id: 5, label: HEAD, length: 0.07868014639206569, volume: 0.10833965947294219, height: 0.8795180722891567}
- {id: 6, label: ARM_A, length: 0.1634608454792792, volume: 0.102700357878755, height: 0.6537916371367826}
- {id: 7, label: UNLABELED, length: 0.01546426530793992, volume: 0.000759136753063659,
  height: 0.47590361445783136}
- {id: 8, label: UNLABELED, length: 0.0244685244934406, volume: 0.0016267216137078406,
  height: 0.43975903614457834}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [4, 5]
- [4, 6]
- [6, 7]
- [6, 8]
- [7, 8]
