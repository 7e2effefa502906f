id: syn-3803
topology: ARM+BODY+BODY_LEGS+HEAD_UPARM+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:1590
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 1590
nodes:
- {id: 0, label: ARM_A, length: 0.14263005775019516, volume: 0.09386098427194316,
  height: 0.7065095398428731}
- {id: 1, label: BODY, length: 0.05384441247366069, volume: 0.09766615930999492, height: 0.7345679012345679}
- {id: 2, label: HEAD_UPARM, length: 0.10730542236690578, volume: 0.18163368848300354,
  height: 0.8950617283950618}
- {id: 3, label: BODY_LEGS, length: 0.12746308170531767, volume: 0.28551496702181633,
  height: 0.5555555555555556}
- {id: 4, label: LEG_A, length: 0.21685182356596147, volume: 0.13444951801116184,
  height: 0.2102102102102102}
- {id: 5, label: LOWARM_A, length: 0.12944598100587115, volume: 0.07686453576864535,
  height: 0.6302794022092268}
- {id: 6, label: LEG_B, length: 0.22245922113208802, volume: 0.13001014713343478,
  height: 0.21604938271604937}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
