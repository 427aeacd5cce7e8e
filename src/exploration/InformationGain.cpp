#include <errt/exploration/InformationGain.h>

#include <errt/Exception.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <mutex>
#include <new>
#include <shared_mutex>
#include <unordered_map>

namespace
{
    /** Exact point key; +0.0 added so that -0.0 and 0.0 compare and hash alike. */
    struct PointKey
    {
        double x, y, z;
        explicit PointKey(const Eigen::Vector3d &p) : x(p.x() + 0.0), y(p.y() + 0.0), z(p.z() + 0.0) {}
        bool operator==(const PointKey &o) const { return x == o.x && y == o.y && z == o.z; }
    };

    struct PointKeyHash
    {
        std::size_t operator()(const PointKey &k) const
        {
            std::uint64_t h = 0x9e3779b97f4a7c15ull;
            for (const double d : {k.x, k.y, k.z})
            {
                std::uint64_t b;
                std::memcpy(&b, &d, sizeof b);
                h ^= b + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
                h *= 0xff51afd7ed558ccdull;
                h ^= h >> 33;
            }
            return static_cast<std::size_t>(h);
        }
    };

    using VoxelList = std::vector<std::uint32_t>;
    using VoxelListPtr = std::shared_ptr<const VoxelList>;
}  // namespace

/**
 * Scratch of one evaluation: a stamp per voxel (seen by the current path when equal to current), zeroed by calloc
 * (which can take fresh zero pages from the system instead of clearing memory). A workspace is made once per
 * concurrent caller and reused for every later path.
 */
struct errt::InformationGain::Workspace
{
    struct Free
    {
        void operator()(std::uint32_t *p) const { std::free(p); }
    };
    std::unique_ptr<std::uint32_t[], Free> stamp;
    std::size_t size;
    std::uint32_t current{0};

    explicit Workspace(std::size_t voxels) : stamp(allocate(voxels)), size(voxels) {}

    static std::uint32_t *allocate(std::size_t n)
    {
        auto *p = static_cast<std::uint32_t *>(std::calloc(std::max<std::size_t>(n, 1), sizeof(std::uint32_t)));
        if (!p)
            throw std::bad_alloc();
        return p;
    }

    /** Start a new path: bump the stamp, clearing the array on wrap-around. */
    std::uint32_t next()
    {
        if (current == std::numeric_limits<std::uint32_t>::max())
        {
            stamp.reset(allocate(size));
            current = 0;
        }
        return ++current;
    }
};

struct errt::InformationGain::Impl
{
    mutable std::shared_mutex cacheMutex;
    std::unordered_map<PointKey, VoxelListPtr, PointKeyHash> cache;

    std::mutex poolMutex;
    std::vector<std::unique_ptr<Workspace>> pool;

    std::atomic<std::size_t> pointsEvaluated{0}, cacheHits{0}, pointsComputed{0}, rays{0}, cells{0};
};

namespace
{
    /** Borrow a workspace from the pool for the lifetime of this object. */
    template <typename Impl, typename Workspace>
    class WorkspaceLease
    {
    public:
        WorkspaceLease(Impl &impl, std::size_t voxels) : impl_(impl)
        {
            {
                std::lock_guard<std::mutex> lock(impl_.poolMutex);
                if (!impl_.pool.empty())
                {
                    ws_ = std::move(impl_.pool.back());
                    impl_.pool.pop_back();
                }
            }
            if (!ws_)
                ws_ = std::make_unique<Workspace>(voxels);
        }
        ~WorkspaceLease()
        {
            std::lock_guard<std::mutex> lock(impl_.poolMutex);
            impl_.pool.push_back(std::move(ws_));
        }
        WorkspaceLease(const WorkspaceLease &) = delete;
        WorkspaceLease &operator=(const WorkspaceLease &) = delete;
        Workspace &get() { return *ws_; }

    private:
        Impl &impl_;
        std::unique_ptr<Workspace> ws_;
    };
}  // namespace

errt::InformationGain::InformationGain(std::shared_ptr<const SensorVisibility> visibility, const Options &options)
    : visibility_(std::move(visibility)), options_(options), impl_(std::make_unique<Impl>())
{
    if (!visibility_)
        throw Exception("InformationGain: the sensor visibility is null");
    if (visibility_->map().voxelCount() > std::numeric_limits<std::uint32_t>::max())
        throw Exception("InformationGain: the map has more voxels (" + std::to_string(visibility_->map().voxelCount()) +
                        ") than 32-bit indices address");
}

errt::InformationGain::InformationGain(std::shared_ptr<const PlanningMap> map,
                                       std::shared_ptr<const SensorModel> sensor, const Options &options)
    : InformationGain(std::make_shared<const SensorVisibility>(std::move(map), std::move(sensor)), options)
{
}

errt::InformationGain::InformationGain(std::shared_ptr<const SensorVisibility> visibility)
    : InformationGain(std::move(visibility), Options())
{
}

errt::InformationGain::InformationGain(std::shared_ptr<const PlanningMap> map,
                                       std::shared_ptr<const SensorModel> sensor)
    : InformationGain(std::move(map), std::move(sensor), Options())
{
}

errt::InformationGain::~InformationGain() = default;

std::size_t errt::InformationGain::accumulate(const std::vector<Eigen::Vector3d> &path, Workspace &ws,
                                              std::vector<std::size_t> *perPoint,
                                              std::vector<std::uint32_t> *voxels) const
{
    for (std::size_t j = 0; j < path.size(); ++j)
        if (!path[j].allFinite())
            throw Exception("InformationGain: path point " + std::to_string(j) + " is not finite");
    Impl &impl = *impl_;
    const std::uint32_t stamp = ws.next();
    std::size_t total = 0, hits = 0, computed = 0;
    SensorVisibility::Stats vs;
    if (perPoint)
        perPoint->assign(path.size(), 0);
    for (std::size_t j = 0; j < path.size(); ++j)
    {
        const PointKey key(path[j]);
        VoxelListPtr cached;
        if (options_.cacheCapacity > 0)
        {
            std::shared_lock<std::shared_mutex> lock(impl.cacheMutex);
            const auto it = impl.cache.find(key);
            if (it != impl.cache.end())
                cached = it->second;
        }
        const VoxelList *list;
        if (cached)
        {
            ++hits;
            list = cached.get();
        }
        else
        {
            ++computed;
            auto fresh = std::make_shared<VoxelList>();
            visibility_->visibleFrom(path[j], *fresh, &vs);
            fresh->shrink_to_fit();
            if (options_.cacheCapacity > 0)
            {
                std::unique_lock<std::shared_mutex> lock(impl.cacheMutex);
                if (impl.cache.size() < options_.cacheCapacity)
                    impl.cache.emplace(key, fresh);
            }
            cached = std::move(fresh);
            list = cached.get();
        }
        std::size_t added = 0;
        for (const std::uint32_t i : *list)
        {
            if (ws.stamp[i] == stamp)
                continue;
            ws.stamp[i] = stamp;
            ++added;
            if (voxels)
                voxels->push_back(i);
        }
        if (perPoint)
            (*perPoint)[j] = added;
        total += added;
    }
    impl.pointsEvaluated += path.size();
    impl.cacheHits += hits;
    impl.pointsComputed += computed;
    impl.rays += vs.rays;
    impl.cells += vs.cells;
    return total;
}

errt::InformationGain::Result errt::InformationGain::evaluate(const std::vector<Eigen::Vector3d> &path) const
{
    WorkspaceLease<Impl, Workspace> lease(*impl_, map().voxelCount());
    Result r;
    r.gain = accumulate(path, lease.get(), &r.newPerPoint, &r.voxels);
    return r;
}

std::size_t errt::InformationGain::gain(const std::vector<Eigen::Vector3d> &path) const
{
    WorkspaceLease<Impl, Workspace> lease(*impl_, map().voxelCount());
    return accumulate(path, lease.get(), nullptr, nullptr);
}

std::vector<errt::InformationGain::Result> errt::InformationGain::evaluateAll(
    const std::vector<std::vector<Eigen::Vector3d>> &paths) const
{
    WorkspaceLease<Impl, Workspace> lease(*impl_, map().voxelCount());
    std::vector<Result> out(paths.size());
    for (std::size_t i = 0; i < paths.size(); ++i)
        out[i].gain = accumulate(paths[i], lease.get(), &out[i].newPerPoint, &out[i].voxels);
    return out;
}

std::vector<std::size_t> errt::InformationGain::gains(const std::vector<std::vector<Eigen::Vector3d>> &paths) const
{
    WorkspaceLease<Impl, Workspace> lease(*impl_, map().voxelCount());
    std::vector<std::size_t> out(paths.size());
    for (std::size_t i = 0; i < paths.size(); ++i)
        out[i] = accumulate(paths[i], lease.get(), nullptr, nullptr);
    return out;
}

std::vector<std::uint32_t> errt::InformationGain::visibleFrom(const Eigen::Vector3d &point) const
{
    Result r = evaluate({point});
    return std::move(r.voxels);
}

std::size_t errt::InformationGain::cacheSize() const
{
    std::shared_lock<std::shared_mutex> lock(impl_->cacheMutex);
    return impl_->cache.size();
}

void errt::InformationGain::clearCache()
{
    std::unique_lock<std::shared_mutex> lock(impl_->cacheMutex);
    impl_->cache.clear();
}

errt::InformationGain::Stats errt::InformationGain::stats() const
{
    Stats s;
    s.pointsEvaluated = impl_->pointsEvaluated.load();
    s.cacheHits = impl_->cacheHits.load();
    s.pointsComputed = impl_->pointsComputed.load();
    s.rays = impl_->rays.load();
    s.cells = impl_->cells.load();
    return s;
}

void errt::InformationGain::resetStats()
{
    impl_->pointsEvaluated = 0;
    impl_->cacheHits = 0;
    impl_->pointsComputed = 0;
    impl_->rays = 0;
    impl_->cells = 0;
}
