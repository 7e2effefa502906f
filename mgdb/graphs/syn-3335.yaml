id: syn-3335
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: walk_l~1-1
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: walk_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.11358046860779134, volume: 0.09680227496953166,
  height: 0.6913502109704639}
- {id: 1, label: LEG_B, length: 0.26542070755444097, volume: 0.24386280540885613,
  height: 0.2738029719317557}
- {id: 2, label: BODY, length: 0.02600440171314884, volume: 0.03725842957460391, height: 0.7784810126582279}
- {id: 3, label: HEAD_UPARM, length: 0.07768239328226552, volume: 0.1501363821020254,
  height: 0.9047995780590719}
- {id: 4, label: LOWBODY, length: 0.07415281343105395, volume: 0.15582380593117057,
  height: 0.6521624472573839}
- {id: 5, label: LEG_A, length: 0.276001503432793, volume: 0.2240148569438802, height: 0.24294060370009743}
- {id: 6, label: ARM_A, length: 0.16715771197850635, volume: 0.0921014450699321, height: 0.6932333177058916}
edges:
- [0, 2]
- [0, 4]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [3, 6]
- [4, 5]
