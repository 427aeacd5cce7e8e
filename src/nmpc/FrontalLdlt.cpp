#include "FrontalLdlt.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace
{
    /** Bunch-Kaufman's growth constant (1 + sqrt(17)) / 8. */
    constexpr double kAlpha = 0.6403882032022076;

    /** Symmetric adjacency (no diagonal, no duplicates) in compressed form. */
    struct Graph
    {
        std::vector<int> start, adj;
        int degree(int v) const { return start[v + 1] - start[v]; }
    };

    bool buildGraph(int n, int nonzeros, const int *rows, const int *cols, int base, Graph &g)
    {
        std::vector<int> count(static_cast<std::size_t>(n) + 1, 0);
        for (int k = 0; k < nonzeros; ++k)
        {
            const int r = rows[k] - base, c = cols[k] - base;
            if (r < 0 || r >= n || c < 0 || c >= n)
                return false;
            if (r != c)
            {
                ++count[r];
                ++count[c];
            }
        }
        g.start.assign(static_cast<std::size_t>(n) + 1, 0);
        for (int v = 0; v < n; ++v)
            g.start[v + 1] = g.start[v] + count[v];
        std::vector<int> fill(g.start.begin(), g.start.end() - 1);
        g.adj.assign(static_cast<std::size_t>(g.start[n]), 0);
        for (int k = 0; k < nonzeros; ++k)
        {
            const int r = rows[k] - base, c = cols[k] - base;
            if (r != c)
            {
                g.adj[fill[r]++] = c;
                g.adj[fill[c]++] = r;
            }
        }
        // Sort and deduplicate each list in place.
        std::vector<int> start(g.start);
        int out = 0;
        for (int v = 0; v < n; ++v)
        {
            auto b = g.adj.begin() + start[v], e = g.adj.begin() + start[v + 1];
            std::sort(b, e);
            e = std::unique(b, e);
            g.start[v] = out;
            for (auto it = b; it != e; ++it)
                g.adj[out++] = *it;
        }
        g.start[n] = out;
        g.adj.resize(static_cast<std::size_t>(out));
        return true;
    }

    /** BFS from root over unvisited vertices (mark = stamp); returns the levels' vertices in visit order. */
    int bfsDepth(const Graph &g, int root, std::vector<int> &mark, int stamp, std::vector<int> &queue,
                 int &lastLevelStart)
    {
        queue.clear();
        queue.push_back(root);
        mark[root] = stamp;
        int depth = 0;
        std::size_t levelBegin = 0;
        lastLevelStart = 0;
        while (levelBegin < queue.size())
        {
            const std::size_t levelEnd = queue.size();
            lastLevelStart = static_cast<int>(levelBegin);
            for (std::size_t q = levelBegin; q < levelEnd; ++q)
            {
                const int v = queue[q];
                for (int k = g.start[v]; k < g.start[v + 1]; ++k)
                    if (mark[g.adj[k]] != stamp)
                    {
                        mark[g.adj[k]] = stamp;
                        queue.push_back(g.adj[k]);
                    }
            }
            levelBegin = levelEnd;
            if (levelBegin < queue.size())
                ++depth;
        }
        return depth;
    }

    /** Front statistics of an elimination order without delays. */
    void frontStatistics(const Graph &g, const std::vector<int> &order, errt::detail::FrontalOrdering &result)
    {
        const int n = static_cast<int>(order.size());
        std::vector<int> pos(static_cast<std::size_t>(n));
        for (int k = 0; k < n; ++k)
            pos[order[k]] = k;
        std::vector<int> delta(static_cast<std::size_t>(n) + 1, 0);
        for (int w = 0; w < n; ++w)
        {
            int first = pos[w];
            for (int k = g.start[w]; k < g.start[w + 1]; ++k)
                first = std::min(first, pos[g.adj[k]]);
            ++delta[first];
            --delta[pos[w] + 1];
        }
        result.maxFront = 0;
        result.factorEntries = 0;
        result.operations = 0.0;
        int front = 0;
        for (int k = 0; k < n; ++k)
        {
            front += delta[k];
            result.maxFront = std::max<std::size_t>(result.maxFront, static_cast<std::size_t>(front));
            result.factorEntries += static_cast<std::size_t>(front - 1);
            result.operations += 0.5 * static_cast<double>(front) * static_cast<double>(front);
        }
    }
}  // namespace

bool errt::detail::frontalOrdering(int n, int nonzeros, const int *rows, const int *cols, int base,
                                   FrontalOrdering &result)
{
    result = FrontalOrdering{};
    if (n < 0 || nonzeros < 0)
        return false;
    Graph g;
    if (!buildGraph(n, nonzeros, rows, cols, base, g))
        return false;
    std::vector<int> mark(static_cast<std::size_t>(n), 0), visited(static_cast<std::size_t>(n), 0), queue;
    int stamp = 0;
    std::vector<int> order;
    order.reserve(static_cast<std::size_t>(n));
    std::vector<int> neighbours;
    for (int seed = 0; seed < n; ++seed)
    {
        if (visited[seed])
            continue;
        // Pseudo-peripheral root (George and Liu): a vertex of least degree in the last BFS level, until the
        // eccentricity stops growing.
        int root = seed;
        int lastLevel = 0;
        int depth = bfsDepth(g, root, mark, ++stamp, queue, lastLevel);
        for (int round = 0; round < 8; ++round)
        {
            int best = queue[static_cast<std::size_t>(lastLevel)];
            for (std::size_t q = static_cast<std::size_t>(lastLevel); q < queue.size(); ++q)
                if (g.degree(queue[q]) < g.degree(best))
                    best = queue[q];
            const int d = bfsDepth(g, best, mark, ++stamp, queue, lastLevel);
            if (d <= depth)
                break;
            depth = d;
            root = best;
        }
        // Cuthill-McKee from the root, neighbours by increasing degree; reversed below.
        const std::size_t componentStart = order.size();
        order.push_back(root);
        visited[root] = 1;
        for (std::size_t q = componentStart; q < order.size(); ++q)
        {
            const int v = order[q];
            neighbours.clear();
            for (int k = g.start[v]; k < g.start[v + 1]; ++k)
                if (!visited[g.adj[k]])
                {
                    visited[g.adj[k]] = 1;
                    neighbours.push_back(g.adj[k]);
                }
            std::stable_sort(neighbours.begin(), neighbours.end(),
                             [&](int a, int b) { return g.degree(a) < g.degree(b); });
            order.insert(order.end(), neighbours.begin(), neighbours.end());
        }
        std::reverse(order.begin() + static_cast<std::ptrdiff_t>(componentStart), order.end());
    }
    result.order = std::move(order);
    frontStatistics(g, result.order, result);
    return true;
}

int errt::detail::FrontalLdlt::addSlot(int variable)
{
    if (static_cast<std::size_t>(size_) == cap_)
        grow();
    const int s = size_++;
    slotVar_[s] = variable;
    summed_[s] = 0;
    slotOf_[variable] = s;
    double *row = front_.data() + s;  // at(s, c) for c <= s is front_[c * cap_ + s]
    for (int c = 0; c <= s; ++c)
        row[static_cast<std::size_t>(c) * cap_] = 0.0;
    maxFront_ = std::max<std::size_t>(maxFront_, static_cast<std::size_t>(size_));
    return s;
}

void errt::detail::FrontalLdlt::grow()
{
    const std::size_t cap = std::max<std::size_t>(16, 2 * cap_);
    std::vector<double> front(cap * cap, 0.0);
    for (int j = 0; j < size_; ++j)
        for (int i = j; i < size_; ++i)
            front[static_cast<std::size_t>(j) * cap + i] = front_[static_cast<std::size_t>(j) * cap_ + i];
    front_.swap(front);
    cap_ = cap;
    slotVar_.resize(cap);
    summed_.resize(cap);
    colR_.resize(cap);
    colS_.resize(cap);
}

void errt::detail::FrontalLdlt::removeSlot(int slot)
{
    const int last = size_ - 1;
    slotOf_[slotVar_[slot]] = -1;
    if (slot != last)
    {
        for (int c = 0; c < last; ++c)
            if (c != slot)
                at(slot, c) = at(last, c);
        at(slot, slot) = at(last, last);
        slotVar_[slot] = slotVar_[last];
        summed_[slot] = summed_[last];
        slotOf_[slotVar_[slot]] = slot;
    }
    size_ = last;
}

void errt::detail::FrontalLdlt::eliminate1(int r)
{
    const int f = size_;
    const double d = at(r, r);
    const double dinv = d != 0.0 ? 1.0 / d : 0.0;
    if (d < 0.0)
        ++negative_;
    if (d != 0.0)
        ++rank_;
    double *c = colR_.data();
    for (int i = 0; i < f; ++i)
        c[i] = at(i, r);
    pivotInts_.push_back(static_cast<int>(body_.size()));
    pivotReals_.push_back(static_cast<int>(reals_.size()));
    body_.push_back(1);
    body_.push_back(slotVar_[r]);
    body_.push_back(d != 0.0 ? f - 1 : 0);
    reals_.push_back(dinv);
    if (d != 0.0)
    {
        const std::size_t b0 = body_.size(), r0 = reals_.size();
        body_.resize(b0 + static_cast<std::size_t>(f - 1));
        reals_.resize(r0 + static_cast<std::size_t>(f - 1));
        int *idx = body_.data() + b0;
        double *l = reals_.data() + r0;
        for (int i = 0; i < f; ++i)
            if (i != r)
            {
                *idx++ = slotVar_[i];
                *l++ = c[i] * dinv;
            }
        c[r] = 0.0;
        const double *__restrict cc = c;
        for (int j = 0; j < f; ++j)
        {
            const double s = cc[j] * dinv;
            if (s == 0.0)
                continue;
            double *__restrict col = front_.data() + static_cast<std::size_t>(j) * cap_;
            for (int i = j; i < f; ++i)
                col[i] -= cc[i] * s;
        }
    }
    removeSlot(r);
}

void errt::detail::FrontalLdlt::eliminate2(int r, int s)
{
    const int f = size_;
    const double a = at(r, r), b = at(r, s), cc = at(s, s);
    const double det = a * cc - b * b;
    const double e11 = cc / det, e12 = -b / det, e22 = a / det;
    if (det < 0.0)
        negative_ += 1;
    else if (a + cc < 0.0)
        negative_ += 2;
    rank_ += 2;
    double *cr = colR_.data();
    double *cs = colS_.data();
    for (int i = 0; i < f; ++i)
    {
        cr[i] = at(i, r);
        cs[i] = at(i, s);
    }
    cr[r] = cr[s] = cs[r] = cs[s] = 0.0;
    pivotInts_.push_back(static_cast<int>(body_.size()));
    pivotReals_.push_back(static_cast<int>(reals_.size()));
    body_.push_back(2);
    body_.push_back(slotVar_[r]);
    body_.push_back(slotVar_[s]);
    body_.push_back(f - 2);
    reals_.push_back(e11);
    reals_.push_back(e12);
    reals_.push_back(e22);
    for (int i = 0; i < f; ++i)
        if (i != r && i != s)
        {
            body_.push_back(slotVar_[i]);
            reals_.push_back(cr[i] * e11 + cs[i] * e12);
            reals_.push_back(cr[i] * e12 + cs[i] * e22);
        }
    for (int j = 0; j < f; ++j)
    {
        // Row j of L D = [cr_j, cs_j]; the update is A -= [cr cs] D^{-1} [cr cs]^T.
        const double lj1 = cr[j] * e11 + cs[j] * e12, lj2 = cr[j] * e12 + cs[j] * e22;
        if (lj1 == 0.0 && lj2 == 0.0)
            continue;
        double *col = front_.data() + static_cast<std::size_t>(j) * cap_;
        for (int i = j; i < f; ++i)
            col[i] -= cr[i] * lj1 + cs[i] * lj2;
    }
    // Remove the higher slot first so that the lower one keeps its index.
    removeSlot(std::max(r, s));
    removeSlot(std::min(r, s));
}

bool errt::detail::FrontalLdlt::tryPivot(int r, double u)
{
    const int f = size_;
    double colmax = 0.0, partnerValue = 0.0;
    int partner = -1;
    for (int j = 0; j < f; ++j)
    {
        if (j == r)
            continue;
        const double v = std::abs(at(r, j));
        colmax = std::max(colmax, v);
        if (summed_[j] && v > partnerValue)
        {
            partnerValue = v;
            partner = j;
        }
    }
    const double arr = std::abs(at(r, r));
    if (arr > zero_ && arr >= u * colmax)
    {
        eliminate1(r);
        return true;
    }
    if (partner < 0)
        return false;
    const int s = partner;
    double maxR = 0.0, maxS = 0.0;  // largest entries of rows r and s outside the 2x2 block
    for (int j = 0; j < f; ++j)
    {
        if (j == r || j == s)
            continue;
        maxR = std::max(maxR, std::abs(at(r, j)));
        maxS = std::max(maxS, std::abs(at(s, j)));
    }
    const double a = at(r, r), b = at(r, s), c = at(s, s);
    const double det = std::abs(a * c - b * b);
    if (!(det > zero_ * std::max(1.0, std::abs(b))))
        return false;
    // |D^{-1}| [maxR; maxS] <= [1/u; 1/u]
    if (u * (std::abs(c) * maxR + std::abs(b) * maxS) <= det && u * (std::abs(b) * maxR + std::abs(a) * maxS) <= det)
    {
        eliminate2(r, s);
        return true;
    }
    return false;
}

void errt::detail::FrontalLdlt::finalPivots()
{
    // Everything left is fully summed: Bunch-Kaufman on the dense remainder.
    while (size_ > 0)
    {
        const int r = 0;
        double lambda = 0.0;
        int s = -1;
        for (int j = 1; j < size_; ++j)
        {
            const double v = std::abs(at(j, r));
            if (v > lambda)
            {
                lambda = v;
                s = j;
            }
        }
        const double arr = std::abs(at(r, r));
        if (std::max(arr, lambda) <= zero_)
        {
            // A zero row and column: a zero eigenvalue.
            at(r, r) = 0.0;
            eliminate1(r);
            continue;
        }
        if (arr >= kAlpha * lambda)
        {
            eliminate1(r);
            continue;
        }
        double sigma = 0.0;
        for (int j = 0; j < size_; ++j)
            if (j != s)
                sigma = std::max(sigma, std::abs(at(j, s)));
        if (arr * sigma >= kAlpha * lambda * lambda)
            eliminate1(r);
        else if (std::abs(at(s, s)) >= kAlpha * sigma)
            eliminate1(s);
        else
            eliminate2(r, s);
    }
}

errt::detail::FrontalLdlt::Status errt::detail::FrontalLdlt::factorize(int n, int nonzeros, const int *rows,
                                                                       const int *cols, const double *values, int base,
                                                                       const int *order, double threshold)
{
    // Keep the capacity of the previous factorisation (Ipopt factorises matrices of one pattern many times).
    const std::size_t realsCapacity = reals_.size(), bodyCapacity = body_.size();
    ints_.clear();
    reals_.clear();
    body_.clear();
    reals_.reserve(realsCapacity + realsCapacity / 8);
    body_.reserve(bodyCapacity + bodyCapacity / 8);
    pivotInts_.clear();
    pivotReals_.clear();
    negative_ = rank_ = delayed_ = 0;
    maxFront_ = 0;
    size_ = 0;
    if (n < 0 || nonzeros < 0 || order == nullptr)
        return Status::Invalid;
    const double u = std::clamp(std::isfinite(threshold) ? threshold : 0.0, 0.0, 0.5);

    // Position of each variable; each entry is assembled at the step of its earlier variable.
    std::vector<int> &pos = pos_;
    pos.assign(static_cast<std::size_t>(n), -1);
    for (int k = 0; k < n; ++k)
    {
        const int v = order[k];
        if (v < 0 || v >= n || pos[v] >= 0)
            return Status::Invalid;
        pos[v] = k;
    }
    std::vector<int> &start = start_;
    start.assign(static_cast<std::size_t>(n) + 1, 0);
    double largest = 0.0;
    for (int k = 0; k < nonzeros; ++k)
    {
        const int r = rows[k] - base, c = cols[k] - base;
        if (r < 0 || r >= n || c < 0 || c >= n)
            return Status::Invalid;
        ++start[std::min(pos[r], pos[c]) + 1];
        largest = std::max(largest, std::abs(values[k]));
    }
    for (int k = 0; k < n; ++k)
        start[k + 1] += start[k];
    std::vector<int> &fill = fill_;
    fill.assign(start.begin(), start.end() - 1);
    std::vector<int> &other = other_;
    std::vector<double> &value = value_;
    other.resize(static_cast<std::size_t>(nonzeros));
    value.resize(static_cast<std::size_t>(nonzeros));
    for (int k = 0; k < nonzeros; ++k)
    {
        const int r = rows[k] - base, c = cols[k] - base;
        const int step = std::min(pos[r], pos[c]);
        const int o = pos[r] == step ? c : r;
        other[fill[step]] = o;
        value[fill[step]++] = values[k];
    }
    // Exact zeros only (as MA27 with CNTL(3) = 0), on the scale of the largest entry.
    zero_ = std::numeric_limits<double>::min() * std::max(1.0, largest);

    slotOf_.assign(static_cast<std::size_t>(n), -1);
    delayedOnce_.assign(static_cast<std::size_t>(n), 0);
    if (cap_ == 0)
        grow();
    for (int k = 0; k < n; ++k)
    {
        const int v = order[k];
        int sv = slotOf_[v] >= 0 ? slotOf_[v] : addSlot(v);
        for (int e = start[k]; e < start[k + 1]; ++e)
        {
            const int w = other[e];
            int sw = slotOf_[w];
            if (sw < 0)
            {
                sw = addSlot(w);
                sv = slotOf_[v];  // addSlot may grow the front, slots keep their indices
            }
            at(sv, sw) += value[e];
        }
        summed_[sv] = 1;
        if (k + 1 == n)
            break;
        // Eliminate what passes the threshold tests; the others wait.
        bool progress = true;
        while (progress)
        {
            progress = false;
            for (int r = 0; r < size_; ++r)
                if (summed_[r] && tryPivot(r, u))
                {
                    progress = true;
                    break;
                }
        }
        for (int r = 0; r < size_; ++r)
            if (summed_[r] && !delayedOnce_[slotVar_[r]])
            {
                delayedOnce_[slotVar_[r]] = 1;
                ++delayed_;
            }
    }
    // Threshold pivots on the last front, then Bunch-Kaufman for whatever is left.
    bool progress = true;
    while (progress && size_ > 0)
    {
        progress = false;
        for (int r = 0; r < size_; ++r)
            if (tryPivot(r, u))
            {
                progress = true;
                break;
            }
    }
    finalPivots();

    // Flatten: [pivots, int offsets, real offsets, body].
    const int pivots = static_cast<int>(pivotInts_.size());
    ints_.reserve(1 + 2 * static_cast<std::size_t>(pivots) + body_.size());
    ints_.push_back(pivots);
    ints_.insert(ints_.end(), pivotInts_.begin(), pivotInts_.end());
    ints_.insert(ints_.end(), pivotReals_.begin(), pivotReals_.end());
    ints_.insert(ints_.end(), body_.begin(), body_.end());
    return rank_ == n ? Status::Success : Status::Singular;
}

void errt::detail::FrontalLdlt::solveStored(const int *integers, const double *reals, double *rhs)
{
    const int pivots = integers[0];
    const int *intOffset = integers + 1;
    const int *realOffset = integers + 1 + pivots;
    const int *body = integers + 1 + 2 * pivots;
    // Forward: L y = b.
    for (int p = 0; p < pivots; ++p)
    {
        const int *rec = body + intOffset[p];
        const double *val = reals + realOffset[p];
        if (rec[0] == 1)
        {
            const double bv = rhs[rec[1]];
            const int count = rec[2];
            const int *idx = rec + 3;
            const double *l = val + 1;
            if (bv != 0.0)
                for (int t = 0; t < count; ++t)
                    rhs[idx[t]] -= l[t] * bv;
        }
        else
        {
            const double bv = rhs[rec[1]], bw = rhs[rec[2]];
            const int count = rec[3];
            const int *idx = rec + 4;
            const double *l = val + 3;
            for (int t = 0; t < count; ++t)
                rhs[idx[t]] -= l[2 * t] * bv + l[2 * t + 1] * bw;
        }
    }
    // D z = y and L^T x = z, last pivot first.
    for (int p = pivots - 1; p >= 0; --p)
    {
        const int *rec = body + intOffset[p];
        const double *val = reals + realOffset[p];
        if (rec[0] == 1)
        {
            const int count = rec[2];
            const int *idx = rec + 3;
            const double *l = val + 1;
            double x = val[0] * rhs[rec[1]];
            for (int t = 0; t < count; ++t)
                x -= l[t] * rhs[idx[t]];
            rhs[rec[1]] = x;
        }
        else
        {
            const double bv = rhs[rec[1]], bw = rhs[rec[2]];
            double xv = val[0] * bv + val[1] * bw;
            double xw = val[1] * bv + val[2] * bw;
            const int count = rec[3];
            const int *idx = rec + 4;
            const double *l = val + 3;
            for (int t = 0; t < count; ++t)
            {
                const double xi = rhs[idx[t]];
                xv -= l[2 * t] * xi;
                xw -= l[2 * t + 1] * xi;
            }
            rhs[rec[1]] = xv;
            rhs[rec[2]] = xw;
        }
    }
}
