id: syn-0041
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: variant
  name: arm_raised_l~1-0
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: arm_raised_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.15041034554982666, volume: 0.08669260700389105,
  height: 0.5609951845906902}
- {id: 1, label: BODY, length: 0.012080230977707553, volume: 0.01727626459143969,
  height: 0.644194756554307}
- {id: 2, label: HEAD, length: 0.11406155982294153, volume: 0.11066147859922179, height: 0.7573033707865168}
- {id: 3, label: LOWBODY, length: 0.08079465511820014, volume: 0.22116731517509727,
  height: 0.5557116104868914}
- {id: 4, label: ARM_A, length: 0.10863161990801039, volume: 0.08653696498054475,
  height: 0.747191011235955}
- {id: 5, label: LEG_B, length: 0.23202529399021027, volume: 0.2446692607003891, height: 0.23246510044262858}
- {id: 6, label: LOWARM_A, length: 0.08134456410632714, volume: 0.01385214007782101,
  height: 0.9346910112359551}
- {id: 7, label: LEG_A, length: 0.22065173052677645, volume: 0.21914396887159532,
  height: 0.230426252898163}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
- [2, 6]
- [3, 4]
- [3, 5]
- [3, 7]
- [4, 6]
- [5, 7]
