// The bench summary's statistics (cli/bench/stats.hpp): medians and the
// bootstrap interval of a ratio of two medians.
#include <cmath>
#include <vector>

#include "stats.hpp"

#include "cmocka_cxx.hpp"  // last: its macros clash with standard headers

using namespace cli::bench;

namespace
{
    void test_median_of_odd_even_and_no_values(void **)
    {
        assert_true(median({3.0, 1.0, 2.0}) == 2.0);
        assert_true(median({4.0, 1.0, 3.0, 2.0}) == 2.5);
        assert_true(std::isnan(median({})));
    }

    void test_interval_of_samples_that_do_not_vary_is_their_ratio(void **)
    {
        const Interval i = medianRatioInterval({1.0, 1.0, 1.0, 1.0}, {2.0, 2.0, 2.0});
        assert_true(i.lo == 0.5 && i.hi == 0.5);
    }

    void test_interval_holds_the_ratio_and_is_reproducible(void **)
    {
        // Ten planning times each, kappa about half the baseline's, both spread.
        const std::vector<double> k{0.010, 0.012, 0.011, 0.030, 0.009, 0.014, 0.020, 0.013, 0.010, 0.016};
        const std::vector<double> b{0.022, 0.025, 0.019, 0.060, 0.024, 0.028, 0.021, 0.050, 0.026, 0.023};
        const double ratio = median(k) / median(b);
        const Interval i = medianRatioInterval(k, b);
        assert_true(i.lo < ratio && ratio < i.hi);
        assert_true(i.hi < 1.0);  // clearly faster: the interval stays below 1
        const Interval again = medianRatioInterval(k, b);
        assert_true(again.lo == i.lo && again.hi == i.hi);
        // Overlapping samples: an interval that contains 1.
        const Interval same = medianRatioInterval(k, {0.011, 0.013, 0.010, 0.025, 0.012, 0.015, 0.009, 0.018,
                                                      0.014, 0.012});
        assert_true(same.lo < 1.0 && 1.0 < same.hi);
        // More seeds of the same spread: a narrower interval.
        std::vector<double> k3, b3;
        for (int rep = 0; rep < 3; ++rep)
        {
            k3.insert(k3.end(), k.begin(), k.end());
            b3.insert(b3.end(), b.begin(), b.end());
        }
        const Interval narrow = medianRatioInterval(k3, b3);
        assert_true(narrow.hi - narrow.lo < i.hi - i.lo);
    }

    void test_interval_without_a_sample_is_unknown(void **)
    {
        const Interval none = medianRatioInterval({}, {1.0});
        assert_true(std::isnan(none.lo) && std::isnan(none.hi));
        const Interval zero = medianRatioInterval({1.0}, {0.0, 0.0});
        assert_true(std::isnan(zero.lo) && std::isnan(zero.hi));
    }
}  // namespace

int main()
{
    const CMUnitTest tests[] = {
        cmocka_unit_test(test_median_of_odd_even_and_no_values),
        cmocka_unit_test(test_interval_of_samples_that_do_not_vary_is_their_ratio),
        cmocka_unit_test(test_interval_holds_the_ratio_and_is_reproducible),
        cmocka_unit_test(test_interval_without_a_sample_is_unknown),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}
