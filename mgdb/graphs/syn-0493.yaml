id: syn-0493
topology: ARM+BODY+BODY_ARM+HEAD+LEG*2+LOWARM/c2
provenance:
  kind: synthetic
  unit: variant
  name: hands_on_hips~1-2
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: hands_on_hips
  seed: 1
  index: 2
  pose: hands_on_hips
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.21700942249792887, volume: 0.20110011001100112,
  height: 0.2554677659452651}
- {id: 1, label: BODY_ARM, length: 0.17554584933256528, volume: 0.17315731573157317,
  height: 0.7181533646322378}
- {id: 2, label: LOWARM_A, length: 0.016979877415527606, volume: 0.013641364136413644,
  height: 0.5535993740219092}
- {id: 3, label: LOWBODY, length: 0.06431397545117447, volume: 0.11397139713971399,
  height: 0.6540492957746479}
- {id: 4, label: LEG_A, length: 0.22808644930401625, volume: 0.21375137513751377,
  height: 0.2636653252850435}
- {id: 5, label: BODY, length: 0.024998846233234, volume: 0.03311331133113311, height: 0.7605633802816902}
- {id: 6, label: HEAD, length: 0.08448591788802985, volume: 0.11738173817381739, height: 0.8943661971830986}
- {id: 7, label: ARM_A, length: 0.18857966187752367, volume: 0.1338833883388339, height: 0.7064001657000829}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 7]
- [3, 4]
- [3, 5]
- [3, 7]
- [4, 7]
- [5, 6]
- [5, 7]
- [6, 7]
