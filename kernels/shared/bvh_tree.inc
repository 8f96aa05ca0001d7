// One tree's traversal, a template that bvh.h expands once per level: TIDE_TREE_FN names the
// function; with TIDE_TREE_INSTANCES (the top-level tree of a scene with instances) a leaf
// record may be an instance, whose ray bvh.h's trace_instance carries into the group's own tree.
// Updates *best with the closest hit with t in (0, best->t) found from node `root` and returns
// whether it found one; any_hit != 0 stops at the first hit found (shadow rays). prim_info (scene_types.h) is read
// only in builds with TIDE_SPHERES or TIDE_INSTANCES, to tell the records apart.
// Per node: leaves are intersected at once, inner children go on the stack nearest on top,
// and a stacked child whose entry lies beyond the closest hit found since is skipped.
TIDE_FN int TIDE_TREE_FN(TIDE_GLOBAL const BvhNode* nodes, TIDE_GLOBAL const Triangle* tris,
                         TIDE_GLOBAL const uint* prim_info TIDE_TREE_INSTANCE_PARAMS, uint root,
                         Vec3 org, Vec3 dir, Hit* best, int any_hit) {
#if !defined(TIDE_SPHERES) && !defined(TIDE_TREE_INSTANCES)
    (void)prim_info;
#endif
    WatertightRay wr = watertight_setup(org, dir);
    SlabRay sr = slab_setup(org, dir);
    uint stack_node[TIDE_BVH_STACK];
    real stack_t[TIDE_BVH_STACK];
    int sp = 0, found = 0;
    uint node = root;
    for (;;) {
        TIDE_GLOBAL const BvhNode* nd = nodes + node;
        TIDE_COUNT(best->node_visits++;)
        real entry[TIDE_BVH_WIDTH];
        uint hits = slab_test(sr, nd, best->t, entry);
        const int base = sp;
        while (hits != 0u) {
            uint c = lowest_bit(hits);
            hits &= hits - 1u;
            uint index = nd->child[c], count = nd->count[c];
            if (count == 0u) {  // inner: insert into this node's run of the stack, by entry
                real te = entry[c];
                int j = sp++;
                for (; j > base && stack_t[j - 1] < te; --j) {
                    stack_t[j] = stack_t[j - 1];
                    stack_node[j] = stack_node[j - 1];
                }
                stack_t[j] = te;
                stack_node[j] = index;
                continue;
            }
            for (uint i = index; i < index + count; ++i) {
                TriHit h;
                TIDE_COUNT(best->tri_tests++;)
#ifdef TIDE_TREE_INSTANCES
                if ((prim_info[i] & TIDE_PRIM_INSTANCE) != 0u) {
                    if (trace_instance(nodes, tris, prim_info, instances,
                                       TIDE_PRIM_MATERIAL(prim_info[i]), org, dir, best,
                                       any_hit)) {
                        found = 1;
                        if (any_hit) return 1;
                    }
                    continue;
                }
#endif
#ifdef TIDE_SPHERES
                if ((prim_info[i] & TIDE_PRIM_SPHERE) != 0u) {
                    h.t = sphere_intersect(sphere_center(tris[i]), tris[i].v1x, org, dir, best->t);
                    h.b1 = RL(0.0);
                    h.b2 = RL(0.0);
                } else
#endif
                    h = watertight_intersect(wr, tris[i], best->t);
                if (h.t > RL(0.0)) {
                    best->t = h.t;
                    best->b1 = h.b1;
                    best->b2 = h.b2;
                    best->prim = i;
#ifdef TIDE_TREE_INSTANCES
                    best->inst = TIDE_NO_INSTANCE;
#endif
                    found = 1;
                    if (any_hit) return 1;
                }
            }
        }
        do {
            if (sp == 0) return found;
            --sp;
        } while (stack_t[sp] > best->t * TIDE_SLAB_MARGIN);
        node = stack_node[sp];
    }
}
